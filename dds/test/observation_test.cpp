// vg/observation6: conversion both ways, refusals of what a foreign writer may send, and the
// topic keyed by device and camera (keep last 1 per camera) in-process.
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <thread>

#include <gtest/gtest.h>

#include "test_domain.hpp"
#include "vg/dds/convert.hpp"
#include "vg/dds/reader.hpp"
#include "vg/dds/sample_publisher.hpp"
#include "vg/dds/sample_subscriber.hpp"
#include "vg/dds/writer.hpp"

namespace vg::dds {
namespace {

using namespace std::chrono_literals;
using record::TrackingState;

record::Observation6Sample observation(const char* camera, std::int64_t frame) {
  record::Observation6Sample s;
  s.header = {"mouse6d", frame, 1000 + frame, 2000 + frame};
  s.camera = camera;
  s.state = TrackingState::Tracking;
  s.position_m = std::array<double, 3>{0.02, -0.01, 0.45};
  s.quaternion_wxyz = std::array<double, 4>{0.5, 0.5, 0.5, 0.5};
  for (int i = 0; i < 6; ++i)
    s.points.push_back({i, {0.01 * i, -0.02, 0.0}, {0.03 * i, -0.04 * i}, 1e-4 * (i + 1)});
  return s;
}

std::string refusal(const vg_msg_Observation6& w) {
  try {
    (void)from_wire(w);
  } catch (const record::InvalidSample& e) {
    return e.what();
  }
  return "accepted";
}

TEST(Observation6Wire, BothWaysExactly) {
  const auto s = observation("cam-1", 42);
  const vg_msg_Observation6 w = to_wire(s);
  EXPECT_STREQ(w.device_id, "mouse6d");
  EXPECT_STREQ(w.camera_id, "cam-1");
  EXPECT_EQ(w.frame, 42);
  EXPECT_EQ(w.capture_ns, 1042);
  EXPECT_EQ(w.state, vg_msg_TRACKING);
  EXPECT_EQ(w.point_count, 6);
  EXPECT_EQ(w.points[5].led, 5);
  EXPECT_EQ(w.points[5].normalised[1], -0.2);
  EXPECT_EQ(w.points[6].sigma, 0.0);  // unused slots are zero
  const auto b = from_wire(w);
  EXPECT_EQ(b.header.device, "mouse6d");
  EXPECT_EQ(b.camera, "cam-1");
  EXPECT_EQ(b.header.publish_ns, 2042);
  EXPECT_EQ(b.position_m, s.position_m);
  EXPECT_EQ(b.quaternion_wxyz, s.quaternion_wxyz);
  ASSERT_EQ(b.points.size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(b.points[i].led, s.points[i].led);
    EXPECT_EQ(b.points[i].model_m, s.points[i].model_m);
    EXPECT_EQ(b.points[i].normalised, s.points[i].normalised);
    EXPECT_EQ(b.points[i].sigma, s.points[i].sigma);
  }
}

TEST(Observation6Wire, LostIsZerosOnTheWireAndNoPoseBack) {
  auto s = observation("cam-1", 3);
  s.state = TrackingState::Lost;
  s.position_m.reset();
  s.quaternion_wxyz.reset();
  const vg_msg_Observation6 w = to_wire(s);
  EXPECT_EQ(w.state, vg_msg_LOST);
  EXPECT_EQ(w.position_m[2], 0.0);
  EXPECT_EQ(w.quaternion_wxyz[0], 0.0);
  const auto b = from_wire(w);
  EXPECT_FALSE(b.position_m);
  EXPECT_EQ(b.points.size(), 6u);
}

TEST(Observation6Wire, RefusesWhatAForeignWriterMaySend) {
  const vg_msg_Observation6 good = to_wire(observation("cam-1", 1));
  vg_msg_Observation6 w = good;
  w.point_count = 17;
  EXPECT_EQ(refusal(w), "points: 17 points, at most 16");
  w = good;
  w.points[2].sigma = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(refusal(w), "points: sigma not in (0, 1] (normalised units)");
  w = good;
  w.points[1].normalised[0] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(refusal(w), "points: not a finite number");
  w = good;
  w.points[4].led = 1;
  EXPECT_EQ(refusal(w), "points: LED 1 twice");
  w = good;
  w.camera_id[0] = '\0';
  EXPECT_EQ(refusal(w), "camera: empty camera id");
  w = good;
  w.camera_id[3] = static_cast<char>(0xC0);  // an overlong lead byte
  EXPECT_EQ(refusal(w), "camera: not UTF-8 text");
  w = good;
  w.quaternion_wxyz[0] = 0.9;
  EXPECT_EQ(refusal(w).rfind("quaternion_wxyz: not a unit quaternion", 0), 0u);
  w = good;
  w.point_count = 3;
  EXPECT_EQ(refusal(w), "points: a single-view pose from 3 points (at least 4)");
  // A camera id filling all 65 bytes without a terminator: read within the array, refused.
  w = good;
  std::memset(w.camera_id, 'c', sizeof w.camera_id);
  EXPECT_EQ(refusal(w), "camera: camera id longer than 64 characters");
}

TEST(Observation6Wire, TopicNameAndQos) {
  EXPECT_EQ(topic_name(TopicKind::Observation6), "vg/observation6");
  const QosProfile p = profile_for(TopicKind::Observation6);
  EXPECT_EQ(p.reliability, QosProfile::Reliability::BestEffort);
  EXPECT_EQ(p.durability, QosProfile::Durability::Volatile);
  EXPECT_EQ(p.history_depth, 1);
  EXPECT_EQ(p.liveliness_lease, kStreamLivelinessLease);
}

TEST(Observation6Wire, KeepLastOneIsPerCamera) {
  Participant p(test::test_domain());
  SampleSubscriber sub(p, {TopicKind::Observation6});
  SamplePublisher pub(p);
  ASSERT_TRUE(pub.wait_for_readers(TopicKind::Observation6, 1, 5s));
  const auto unstamped = [](const char* camera, std::int64_t frame) {
    auto o = observation(camera, frame);
    o.header.publish_ns = 0;
    return o;
  };
  for (int i = 0; i < 5; ++i) pub.publish(unstamped("cam-a", i));
  for (int i = 10; i < 13; ++i) pub.publish(unstamped("cam-b", i));
  std::this_thread::sleep_for(50ms);
  std::vector<record::Sample> got;
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (got.size() < 2 && std::chrono::steady_clock::now() < deadline) {
    sub.wait(100ms);
    for (auto& s : sub.take_all()) got.push_back(std::move(s));
  }
  ASSERT_EQ(got.size(), 2u);  // one per (device, camera)
  for (const auto& s : got) {
    const auto& o = std::get<record::Observation6Sample>(s);
    EXPECT_EQ(o.header.frame, o.camera == "cam-a" ? 4 : 12) << o.camera;
    EXPECT_GT(o.header.publish_ns, 0);  // stamped by the publisher
    EXPECT_EQ(o.points.size(), 6u);
  }
  EXPECT_EQ(sub.rejected(), 0u);
}

}  // namespace
}  // namespace vg::dds
