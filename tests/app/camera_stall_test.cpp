// vg-tracker's body (run_tracker, in this process) on the FAKE V4L2 camera of the capture
// tests (these machines have no camera; the fake is the one mock of the project), in real
// time, going silent: what the tracker reports on stderr, on its status samples (the record
// holds every vg/status sample) and in its pose samples.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <regex>
#include <sstream>

#include <nlohmann/json.hpp>

#include "fake_v4l2_device.hpp"
#include "run_command.hpp"
#include "tracker_app.hpp"
#include "vg/synth/synthetic_camera.hpp"

namespace vg::app {
namespace {

using nlohmann::json;

struct TrackerRun {
  int code{-1};
  std::string err;
  std::vector<json> record;
  double seconds{0};
};

std::size_t count_of(const std::string& text, const std::string& pattern) {
  const std::regex re(pattern);
  return static_cast<std::size_t>(
      std::distance(std::sregex_iterator(text.begin(), text.end(), re), std::sregex_iterator()));
}

class CameraStall : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::scratch_dir_for_test("vg-camera-stall");
    capture::testing::FakeDeviceSpec spec;
    spec.real_time = true;
    spec.frame_period_ns = 10'000'000;  // 100 fps
    // The synthetic camera's still 4-DOF mouse, tracked in every frame the camera sends.
    spec.image = synth::SyntheticCamera(synth::make_scene("mouse4d-static")).render(0).image;
    camera_ = std::make_shared<capture::testing::FakeV4l2Device>(spec);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // mouse4d on v4l2:/dev/video0 for `duration_s`, 0.2 s stall timeout, a status sample every
  // 0.1 s, recorded; stderr captured.
  TrackerRun track(double duration_s) {
    TrackerOptions o;
    DeviceOptions d;
    d.mode = Mode::Mouse4d;
    d.device_id = "mouse4d";
    d.source = "v4l2:/dev/video0";
    d.stall_timeout_s = 0.2;
    o.devices = {d};
    o.dds = false;
    o.quiet = true;
    o.status_interval_s = 0.1;
    o.duration_s = duration_s;
    o.record = (dir_ / "r.jsonl").string();
    std::ostringstream err;
    std::streambuf* old = std::cerr.rdbuf(err.rdbuf());
    const auto t0 = std::chrono::steady_clock::now();
    TrackerRun r;
    r.code = run_tracker(o, camera_);
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cerr.rdbuf(old);
    r.err = err.str();
    std::ifstream in(o.record);
    for (std::string line; std::getline(in, line);) r.record.push_back(json::parse(line));
    return r;
  }

  std::filesystem::path dir_;
  std::shared_ptr<capture::testing::FakeV4l2Device> camera_;
};

TEST_F(CameraStall, ASilentCameraIsReportedLostAndItsRecoveryReported) {
  camera_->go_silent(30, 700, -1);  // 0.3 s of frames, 0.7 s of silence, frames again
  const TrackerRun r = track(1.6);
  ASSERT_EQ(r.code, 0) << r.err;
  // stderr: the stall once (not once per restart), the recovery once (the figures are real
  // time: 0.2 s and 0.7 s, late by a busy machine's scheduling at most).
  EXPECT_EQ(count_of(r.err, R"(/dev/video0: stalled: no frame for 0\.[2-4] s)"), 1u) << r.err;
  EXPECT_EQ(count_of(r.err, R"(/dev/video0: frames again after (0\.[7-9]|1\.[0-2]) s without)"), 1u)
      << r.err;
  EXPECT_GE(camera_->stream_starts(), 3);  // restarted every 0.2 s while silent

  // Poses: frame indices keep counting over the silence and no pose is stamped inside it
  // (none invented, none stale): the one gap between two poses is the silence.
  std::vector<std::int64_t> frames, stamps;
  for (const auto& j : r.record)
    if (j["topic"] == "pose4") {
      frames.push_back(j["frame"]);
      stamps.push_back(j["stamp_ns"]);
    }
  ASSERT_GE(frames.size(), 40u);
  for (const auto& j : r.record)
    if (j["topic"] == "pose4") {
      EXPECT_EQ(j["state"], "tracking") << j.dump();
    }
  int long_gaps = 0;
  for (std::size_t i = 1; i < frames.size(); ++i) {
    EXPECT_GT(frames[i], frames[i - 1]);
    if (stamps[i] - stamps[i - 1] > 300'000'000) {
      ++long_gaps;
      EXPECT_GE(stamps[i] - stamps[i - 1], 690'000'000);
      EXPECT_EQ(frames[i - 1], 29);  // the last before the silence
    }
  }
  EXPECT_EQ(long_gaps, 1);
  EXPECT_LT(frames.back(), camera_->frames_sent());

  // Status: tracking state "lost" with the stall while silent, then the recovery once, then
  // tracking again (the mouse is in view in every frame the camera sends).
  std::vector<json> status;
  for (const auto& j : r.record)
    if (j["topic"] == "status") status.push_back(j);
  std::size_t first_stalled = status.size(), recovered = status.size();
  for (std::size_t i = 0; i < status.size(); ++i) {
    const std::string msg = status[i]["message"];
    if (first_stalled == status.size() && msg.find("stalled") != std::string::npos)
      first_stalled = i;
    if (msg.find("frames again") != std::string::npos) {
      EXPECT_EQ(recovered, status.size()) << "the recovery reported twice";
      recovered = i;
    }
  }
  ASSERT_LT(first_stalled, status.size()) << "no status sample reports the stall";
  ASSERT_LT(recovered, status.size()) << "no status sample reports the recovery";
  ASSERT_LT(first_stalled, recovered);
  for (std::size_t i = first_stalled; i < recovered; ++i) {
    EXPECT_EQ(status[i]["state"], "lost") << status[i].dump();
    EXPECT_NE(status[i]["message"].get<std::string>().find("stalled"), std::string::npos);
  }
  // (Before the stall: initialising until the first samples reach the status tap, then
  // tracking; never lost.)
  for (std::size_t i = 0; i < first_stalled; ++i)
    EXPECT_NE(status[i]["state"], "lost") << status[i].dump();
  for (std::size_t i = recovered; i < status.size(); ++i)
    EXPECT_EQ(status[i]["state"], "tracking") << status[i].dump();
  EXPECT_EQ(status.back()["frames_in"].get<std::int64_t>(), frames.back() + 1);
}

TEST_F(CameraStall, ACameraSilentForGoodEndsCleanlyOnTheDuration) {
  camera_->go_silent(10);
  const TrackerRun r = track(0.8);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_LT(r.seconds, 2.5);  // 0.8 s asked, the stop is not held up by the silent camera
  EXPECT_EQ(count_of(r.err, "stalled: no frame"), 1u) << r.err;
  EXPECT_EQ(count_of(r.err, "frames again"), 0u) << r.err;
  EXPECT_GE(camera_->stream_starts(), 2);
  // The last status (written after the stop) still says lost, with the stall.
  json last;
  for (const auto& j : r.record)
    if (j["topic"] == "status") last = j;
  ASSERT_FALSE(last.is_null());
  EXPECT_EQ(last["state"], "lost");
  EXPECT_NE(last["message"].get<std::string>().find("stalled"), std::string::npos) << last.dump();
  EXPECT_EQ(last["frames_in"], 10);
}

}  // namespace
}  // namespace vg::app
