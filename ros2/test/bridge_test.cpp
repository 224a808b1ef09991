// The bridge in one process: samples in, ROS 2 messages out on rt/vg/<device>/..., lost poses
// not published, a device without a ROS 2 name refused and said so, a gone device's writer
// deleted (its ROS 2 readers see it unmatched).
#include "vg/ros2/bridge.hpp"

#include <string>
#include <vector>

#include <dds/dds.h>
#include <gtest/gtest.h>

#include "test_domain.hpp"
#include "vg/dds/error.hpp"
#include "vg/ros2/convert.hpp"

namespace vg::ros2 {
namespace {

// A ROS 2-shaped reader of one topic (the QoS rviz2 uses: reliable, keep last 10).
class RosReader {
 public:
  RosReader(const vg::dds::Participant& p, const dds_topic_descriptor_t* type,
            const std::string& name)
      : topic_(vg::dds::check(dds_create_topic(p.handle(), type, name.c_str(), nullptr, nullptr),
                              "dds_create_topic")),
        reader_(
            vg::dds::check(dds_create_reader(p.handle(), topic_.get(),
                                             vg::dds::Qos(ros_default_profile()).get(), nullptr),
                           "dds_create_reader")) {}

  template <class M, class F>
  int take(F&& each) {
    void* samples[16] = {};
    dds_sample_info_t info[16];
    const int n = dds_take(reader_.get(), samples, info, 16, 16);
    int valid = 0;
    for (int i = 0; i < n; ++i) {
      if (!info[i].valid_data) continue;
      each(*static_cast<const M*>(samples[i]));
      ++valid;
    }
    if (n > 0) dds_return_loan(reader_.get(), samples, n);
    return valid;
  }
  std::uint32_t matched() const {
    dds_subscription_matched_status_t st{};
    dds_get_subscription_matched_status(reader_.get(), &st);
    return st.current_count;
  }

 private:
  vg::dds::Entity topic_;
  vg::dds::Entity reader_;
};

record::Pose6Sample pose(long long frame, bool tracking) {
  record::Pose6Sample s;
  s.header = {"mouse6d", frame, 1'000'000'000LL + frame * 16'666'667LL, 0};
  s.state = tracking ? TrackingState::Tracking : TrackingState::Lost;
  if (tracking) {
    s.position_m = std::array<double, 3>{0.01 * static_cast<double>(frame), 0.0, 0.3};
    s.quaternion_wxyz = std::array<double, 4>{1.0, 0.0, 0.0, 0.0};
    s.euler_deg = std::array<double, 3>{0, 0, 0};
  }
  return s;
}

template <class Pred>
bool eventually(Pred&& pred) {
  for (int i = 0; i < 400; ++i) {
    if (pred()) return true;
    dds_sleepfor(DDS_MSECS(5));
  }
  return false;
}

TEST(Ros2Bridge, PublishesTrackedPosesOnlyOnTheDevicesRosTopic) {
  const vg::dds::Participant p(vg::dds::test::test_domain());
  std::vector<std::string> log;
  Bridge bridge(p, {"cam_frame", "screen_frame"}, [&](const std::string& l) { log.push_back(l); });
  RosReader reader(p, &geometry_msgs_msg_dds__PoseStamped__desc, "rt/vg/mouse6d/pose");
  bridge.handle(pose(0, true));  // creates the writer
  ASSERT_TRUE(eventually([&] { return reader.matched() == 1; }));
  for (long long f = 1; f < 10; ++f) bridge.handle(pose(f, f % 3 != 0));  // 3, 6, 9 lost
  std::vector<double> xs;
  ASSERT_TRUE(eventually([&] {
    reader.take<geometry_msgs_msg_dds__PoseStamped_>([&](const auto& m) {
      EXPECT_STREQ(m.header.frame_id, "cam_frame");
      EXPECT_EQ(m.pose.orientation.w, 1.0);
      xs.push_back(m.pose.position.x);
    });
    return xs.size() >= 7;
  }));
  EXPECT_EQ(xs, (std::vector<double>{0.0, 0.01, 0.02, 0.04, 0.05, 0.07, 0.08}));
  EXPECT_EQ(bridge.counts().poses, 7u);
  EXPECT_EQ(bridge.counts().lost_not_published, 3u);
  ASSERT_FALSE(log.empty());
  EXPECT_EQ(log[0], "publishing rt/vg/mouse6d/pose (geometry_msgs::msg::dds_::PoseStamped_)");
  std::printf("bridge: %zu of 10 poses published (3 lost ones not), frame id checked\n", xs.size());
}

// A tracker on --clock monotonic: its stamps are moved by this machine's offset to ROS time; on
// --clock realtime they are ROS time already and pass as they are (moved again they would be
// the offset late: 56 years on a machine booted today).
TEST(Ros2Bridge, StampsOnTheRealtimeClockAreRosTimeAlready) {
  const vg::dds::Participant p(vg::dds::test::test_domain());
  const auto stamp_of = [&](StampClock clock) {
    BridgeOptions options;
    options.stamps = clock;
    Bridge bridge(p, options, [](const std::string&) {});
    RosReader reader(p, &geometry_msgs_msg_dds__PoseStamped__desc, "rt/vg/mouse6d/pose");
    bridge.handle(pose(0, true));
    EXPECT_TRUE(eventually([&] { return reader.matched() == 1; }));
    bridge.handle(pose(1, true));
    std::vector<std::int64_t> stamps;
    EXPECT_TRUE(eventually([&] {
      reader.take<geometry_msgs_msg_dds__PoseStamped_>([&](const auto& m) {
        stamps.push_back(static_cast<std::int64_t>(m.header.stamp.sec) * 1'000'000'000LL +
                         m.header.stamp.nanosec);
      });
      return stamps.size() >= 2;
    }));
    return stamps.empty() ? std::int64_t{0} : stamps.back();
  };
  const std::int64_t capture = pose(1, true).header.capture_ns;
  EXPECT_EQ(stamp_of(StampClock::Realtime), capture);
  const std::int64_t offset = ClockOffset::now().realtime_minus_monotonic_ns;
  EXPECT_NEAR(static_cast<double>(stamp_of(StampClock::Monotonic) - capture),
              static_cast<double>(offset), 1e6);  // within 1 ms of the offset read here
}

TEST(Ros2Bridge, TriggerEdgesAndCursorOnTheirTopics) {
  const vg::dds::Participant p(vg::dds::test::test_domain());
  Bridge bridge(p, {}, [](const std::string&) {});
  RosReader trig(p, &std_msgs_msg_dds__Bool__desc, "rt/vg/mouse6d/trigger");
  RosReader cur(p, &geometry_msgs_msg_dds__PointStamped__desc, "rt/vg/laser/cursor");
  record::TriggerSample t;
  t.header = {"mouse6d", 5, 1000, 0};
  record::CursorSample c;
  c.header = {"laser", 5, 1000, 0};
  c.visible = true;
  c.screen_px = std::array<double, 2>{100.5, 200.25};
  c.normalised = std::array<double, 2>{0.1, 0.2};
  t.pressed = true;
  bridge.handle(t);
  bridge.handle(c);
  ASSERT_TRUE(eventually([&] { return trig.matched() == 1 && cur.matched() == 1; }));
  t.pressed = false;
  bridge.handle(t);
  c.visible = false;  // hidden: not published
  c.screen_px.reset();
  bridge.handle(c);
  std::vector<bool> edges;
  std::vector<double> ys;
  ASSERT_TRUE(eventually([&] {
    trig.take<std_msgs_msg_dds__Bool_>([&](const auto& m) { edges.push_back(m.data); });
    cur.take<geometry_msgs_msg_dds__PointStamped_>([&](const auto& m) {
      EXPECT_STREQ(m.header.frame_id, "vg_screen");
      EXPECT_EQ(m.point.x, 100.5);
      ys.push_back(m.point.y);
    });
    return edges.size() >= 2 && !ys.empty();
  }));
  EXPECT_EQ(edges, (std::vector<bool>{true, false}));
  EXPECT_EQ(ys, std::vector<double>{200.25});
  EXPECT_EQ(bridge.counts().cursors, 1u);
  EXPECT_EQ(bridge.counts().lost_not_published, 1u);
}

TEST(Ros2Bridge, RefusesDeviceIdsThatAreNoRosNameAndDeletesGoneDevicesWriters) {
  const vg::dds::Participant p(vg::dds::test::test_domain());
  std::vector<std::string> log;
  Bridge bridge(p, {}, [&](const std::string& l) { log.push_back(l); });
  auto bad = pose(1, true);
  bad.header.device = "left-hand";
  bridge.handle(bad);
  bridge.handle(bad);
  EXPECT_EQ(bridge.counts().refused_device_samples, 2u);
  EXPECT_EQ(bridge.counts().poses, 0u);
  ASSERT_EQ(log.size(), 1u);  // said once
  EXPECT_EQ(log[0],
            "device 'left-hand' not bridged: a ROS 2 name token holds only letters, digits "
            "and '_'");

  RosReader reader(p, &geometry_msgs_msg_dds__PoseStamped__desc, "rt/vg/mouse6d/pose");
  bridge.handle(pose(1, true));
  ASSERT_TRUE(eventually([&] { return reader.matched() == 1; }));
  bridge.device_gone(vg::dds::TopicKind::Pose6, "mouse6d");
  EXPECT_TRUE(eventually([&] { return reader.matched() == 0; }));
  EXPECT_EQ(log.back(), "device 'mouse6d' gone: deleted rt/vg/mouse6d/pose");
  bridge.handle(pose(2, true));  // it comes back with its next sample
  EXPECT_TRUE(eventually([&] { return reader.matched() == 1; }));
}

}  // namespace
}  // namespace vg::ros2
