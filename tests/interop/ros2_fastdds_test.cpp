// ROS 2 shapes across vendors: vg-tracker -> vg-ros2-bridge (Cyclone DDS) -> a Fast DDS reader
// of rt/vg/mouse6d/pose (vg_fastdds_ros2_probe, fastddsgen from idl/ros2/, ROS 2's default
// subscription QoS, config/fastdds-loopback.xml). Checks the writer's type name as discovered,
// every sample's bytes against ROS 2's PoseStamped layout built from the tracker's record, the
// fastddsgen-decoded fields, and that a vanished tracker is noticed by the ROS 2 reader within
// 2 s. Skipped when Fast DDS is not installed.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <time.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "child_process.hpp"
#include "interop_support.hpp"
#include "run_command.hpp"
#include "vg/ros2/convert.hpp"

namespace vg::app {
namespace {

using interop::domain;
using interop::now_ns;

std::string probe() {
#ifdef VG_FASTDDS_ROS2_PROBE_EXE
  return interop::with_loopback_profile(VG_FASTDDS_ROS2_PROBE_EXE);
#else
  return "";
#endif
}

// ROS 2's PoseStamped in plain CDR, little endian, as its definition lays it out.
std::string ros2_pose_stamped_hex(std::int32_t sec, std::uint32_t nanosec, const std::string& frame,
                                  const std::array<double, 3>& p,
                                  const std::array<double, 4>& xyzw) {
  std::vector<unsigned char> b{0x00, 0x01, 0x00, 0x00};  // CDR_LE
  const auto u32 = [&](std::uint32_t v) {
    for (int i = 0; i < 4; ++i) b.push_back(static_cast<unsigned char>(v >> (8 * i)));
  };
  const auto f64 = [&](double d) {
    std::uint64_t v;
    std::memcpy(&v, &d, 8);
    for (int i = 0; i < 8; ++i) b.push_back(static_cast<unsigned char>(v >> (8 * i)));
  };
  u32(static_cast<std::uint32_t>(sec));
  u32(nanosec);
  u32(static_cast<std::uint32_t>(frame.size() + 1));
  for (char c : frame) b.push_back(static_cast<unsigned char>(c));
  b.push_back(0);
  while ((b.size() - 4) % 8 != 0) b.push_back(0);  // doubles: 8-aligned from the body's start
  for (double d : p) f64(d);
  for (double d : xyzw) f64(d);
  std::string hex;
  char buf[3];
  for (unsigned char c : b) {
    std::snprintf(buf, sizeof buf, "%02x", c);
    hex += buf;
  }
  return hex;
}

struct PoseLine {
  long long t{0};
  std::int32_t sec{0};
  std::uint32_t nanosec{0};
  std::string frame;
  std::array<double, 3> p{};
  std::array<double, 4> q{};
  std::string hex;
};

std::optional<PoseLine> parse_pose(const std::string& line) {
  if (line.rfind("pose ", 0) != 0) return std::nullopt;
  std::istringstream in(line.substr(5));
  PoseLine l;
  in >> l.t >> l.sec >> l.nanosec >> l.frame;
  for (double& v : l.p) in >> v;
  for (double& v : l.q) in >> v;
  in >> l.hex;
  if (!in) return std::nullopt;
  return l;
}

// All lines of a child's stdout, read on a thread (the pipe must never fill). The child is
// killed when this object goes, so that the thread ends.
class Lines {
 public:
  explicit Lines(dds::test::ChildProcess& child)
      : child_(child), thread_([this, &child] {
          for (auto l = child.read_line(); l; l = child.read_line()) {
            std::lock_guard lock(mutex_);
            lines_.push_back(*l);
          }
        }) {}
  ~Lines() {
    child_.kill(SIGKILL);
    if (thread_.joinable()) thread_.join();
  }
  // Every line, once the child has ended.
  std::vector<std::string> wait_all() {
    if (thread_.joinable()) thread_.join();
    return lines_;
  }
  bool wait_for(const std::string& prefix, double seconds) {
    const long long end = now_ns() + static_cast<long long>(seconds * 1e9);
    while (now_ns() < end) {
      {
        std::lock_guard lock(mutex_);
        for (const auto& l : lines_)
          if (l.rfind(prefix, 0) == 0) return true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return false;
  }
  std::vector<std::string> snapshot() {
    std::lock_guard lock(mutex_);
    return lines_;
  }

 private:
  dds::test::ChildProcess& child_;
  std::mutex mutex_;
  std::vector<std::string> lines_;
  std::thread thread_;
};

// The tracked pose6 lines of a record by capture stamp.
std::map<long long, nlohmann::json> tracked_poses(const std::filesystem::path& rec) {
  std::map<long long, nlohmann::json> tracking;
  std::ifstream in(rec);
  for (std::string line; std::getline(in, line);) {
    auto j = nlohmann::json::parse(line);
    if (j["topic"] != "pose6" || j["state"] != "tracking") continue;
    const long long capture = j["stamp_ns"].get<long long>();
    tracking[capture] = std::move(j);
  }
  return tracking;
}

TEST(Ros2FastDds, AFastDdsReaderOfTheRos2TopicGetsPoseStampedBytesInRos2sLayout) {
  const std::string exe = probe();
  if (exe.empty())
    GTEST_SKIP() << "Fast DDS is not installed (apt-get install libfastrtps-dev fastddsgen): "
                    "nothing checked";
  const auto dir = testing::scratch_dir_for_test("vg-ros2-fastdds");
  const auto rec = dir / "record.jsonl";
  const std::string frame = "vg_test_camera";
  dds::test::ChildProcess reader({exe, "mouse6d", "30"});
  Lines lines(reader);
  ASSERT_TRUE(lines.wait_for("start", 10));
  dds::test::ChildProcess bridge(
      {VG_ROS2_BRIDGE_EXE, "--domain", domain(), "--frame-id", frame, "--duration", "30"});
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const auto offset = ros2::ClockOffset::now();
  const auto r = testing::run_command(
      std::string(VG_TRACKER_EXE) + " --mode mouse6d --domain " + domain() +
          " --source 'synthetic:mouse6d-lissajous?frames=180' --quiet --record " +
          testing::quote(rec.string()),
      dir);
  ASSERT_EQ(r.code, 0) << r.err;
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  // The clocks' offset may drift during the run (NTP slewing): the tolerance grows with it.
  const long long tolerance =
      1'000'000 + std::llabs(ros2::ClockOffset::now().realtime_minus_monotonic_ns -
                             offset.realtime_minus_monotonic_ns);
  reader.kill(SIGKILL);
  bridge.kill(SIGINT);
  EXPECT_EQ(bridge.wait(), 0);
  const auto all = lines.wait_all();

  const auto tracking = tracked_poses(rec);
  bool typed = false;
  int compared = 0;
  for (const auto& line : all) {
    if (line.rfind("writer ", 0) == 0 && line.find(" rt/vg/mouse6d/pose ") != std::string::npos) {
      EXPECT_THAT(line, ::testing::EndsWith(" geometry_msgs::msg::dds_::PoseStamped_"));
      typed = true;
    }
    const auto pose = parse_pose(line);
    if (!pose) continue;
    const long long ros_ns = pose->sec * 1000000000LL + pose->nanosec;
    // The capture stamp it came from: ROS time is CLOCK_REALTIME, the record's CLOCK_MONOTONIC.
    // A late tracker grabs frames back to back, so several may lie within the tolerance: the
    // sample must be the exact ROS 2 layout of one of them.
    const long long capture = ros_ns - offset.realtime_minus_monotonic_ns;
    const nlohmann::json* match = nullptr;
    std::string nearest;
    for (auto it = tracking.lower_bound(capture - tolerance);
         it != tracking.end() && it->first <= capture + tolerance && !match; ++it) {
      const auto p = it->second["position_m"].get<std::array<double, 3>>();
      const auto wxyz = it->second["quaternion_wxyz"].get<std::array<double, 4>>();
      const std::array<double, 4> xyzw{wxyz[1], wxyz[2], wxyz[3], wxyz[0]};
      const std::string want = ros2_pose_stamped_hex(pose->sec, pose->nanosec, frame, p, xyzw);
      if (nearest.empty()) nearest = want;
      if (pose->hex == want && pose->p == p && pose->q == xyzw) match = &it->second;
    }
    ASSERT_NE(match, nullptr) << "no tracked pose within " << tolerance
                              << " ns of the stamp has these bytes: " << line
                              << "\nfirst candidate: " << nearest;
    EXPECT_EQ(pose->frame, frame);
    ++compared;
  }
  EXPECT_TRUE(typed) << "no writer of rt/vg/mouse6d/pose discovered by the Fast DDS reader";
  EXPECT_GE(compared, 60) << "of " << tracking.size() << " tracked poses recorded";
  std::printf(
      "Fast DDS ROS 2 reader: writer rt/vg/mouse6d/pose typed "
      "geometry_msgs::msg::dds_::PoseStamped_; %d PoseStamped samples byte for byte in ROS 2's "
      "layout (stamp within 1 ms of the capture on CLOCK_REALTIME, frame id '%s', position and "
      "x y z w equal to the record) of %zu tracked poses recorded\n",
      compared, frame.c_str(), tracking.size());
  std::filesystem::remove_all(dir);
}

TEST(Ros2FastDds, TheRos2ReaderNoticesAVanishedTrackerWithin2s) {
  const std::string exe = probe();
  if (exe.empty())
    GTEST_SKIP() << "Fast DDS is not installed (apt-get install libfastrtps-dev fastddsgen): "
                    "nothing checked";
  dds::test::ChildProcess reader({exe, "mouse6d", "30"});
  Lines lines(reader);
  ASSERT_TRUE(lines.wait_for("start", 10));
  dds::test::ChildProcess bridge({VG_ROS2_BRIDGE_EXE, "--domain", domain(), "--duration", "30"});
  dds::test::ChildProcess tracker({VG_TRACKER_EXE, "--mode", "mouse6d", "--domain", domain(),
                                   "--source", "synthetic:mouse6d-lissajous?loop=1", "--quiet",
                                   "--duration", "25"});
  ASSERT_TRUE(lines.wait_for("pose ", 15)) << "no PoseStamped reached the Fast DDS reader";
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  tracker.kill(SIGKILL);  // no goodbye: the bridge sees its writers' lease run out
  const long long killed = now_ns();
  tracker.wait();
  ASSERT_TRUE(lines.wait_for("unmatched", 5)) << "the ROS 2 reader never saw the pose writer go";
  long long unmatched = 0;
  int poses = 0;
  for (const auto& l : lines.snapshot()) {
    if (l.rfind("pose ", 0) == 0) ++poses;
    if (l.rfind("unmatched ", 0) == 0 && !unmatched) unmatched = std::stoll(l.substr(10));
  }
  const double gone_ms = static_cast<double>(unmatched - killed) / 1e6;
  EXPECT_LT(gone_ms, 2000);
  EXPECT_GT(poses, 0);
  reader.kill(SIGKILL);
  bridge.kill(SIGINT);
  EXPECT_EQ(bridge.wait(), 0);
  lines.wait_all();
  std::printf(
      "Fast DDS ROS 2 reader: %d PoseStamped samples, then the tracker's SIGKILL noticed after "
      "%.0f ms (rt/vg/mouse6d/pose unmatched: the bridge deleted the gone device's writer)\n",
      poses, gone_ms);
}

}  // namespace
}  // namespace vg::app
