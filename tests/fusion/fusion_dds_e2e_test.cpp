// vg-fuse as a DDS node: a tracker on the paced synthetic camera publishes its observations as
// camera cam0 of a rig the test writes (cam0 moved and turned in the rig's frame, cam1 never
// there); a second tracker publishes as cam9, which the rig does not have; a third, unpaced,
// stamps its frames ahead of the clock. vg-fuse publishes the fused vg/pose6 (here cam0's view
// through the rig), vg/status naming the contributing cameras, the device lost once cam0 stops;
// cam9 is reported once, the stamps ahead refused and counted. docs/fusion.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <vector>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "../app/jsonl_lines.hpp"
#include "../app/run_command.hpp"

namespace vg::app {
namespace {

using nlohmann::json;
using testing::quote;
using testing::read_jsonl;

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

TEST(FusionDds, FusesPublishesStatusAndReportsUnknownCamerasLostDeviceAndBadStamps) {
  const char* domain_env = std::getenv("VG_TEST_DOMAIN");
  const std::string domain = domain_env ? domain_env : std::to_string(VG_TEST_DOMAIN_DEFAULT);
  const auto dir = testing::scratch_dir_for_test("vg-fusion-dds");
  // cam0 0.1 m right, 0.05 m up, 0.2 m back, turned 30 degrees about y; w = cos 15, y = sin 15.
  const double half = 15 * std::numbers::pi / 180;
  {
    std::ofstream rig(dir / "rig.yaml");
    rig << "frame: room\ncameras:\n  - id: cam0\n    position_m: [0.1, -0.05, -0.2]\n"
        << "    quaternion_wxyz: [" << std::cos(half) << ", 0, " << std::sin(half) << ", 0]\n"
        << "  - id: cam1\n    position_m: [0.5, 0, 0]\n    quaternion_wxyz: [1, 0, 0, 0]\n";
  }
  const std::string tracker = std::string(VG_TRACKER_EXE) + " --mode mouse6d --fov 37 --domain " +
                              domain + " --quiet --publish-observations";
  const std::string fuse = std::string(VG_FUSE_EXE) + " --domain " + domain + " --rig " +
                           quote((dir / "rig.yaml").string()) + " --duration 9 --record " +
                           quote((dir / "fused.jsonl").string()) + " 2>" +
                           quote((dir / "fuse.err").string());
  const std::string a = tracker +
                        " --camera-id cam0 --source 'synthetic:mouse6d-lissajous?frames=150'" +
                        " --record " + quote((dir / "cam0.jsonl").string());
  const std::string b =
      tracker + " --camera-id cam9 --source 'synthetic:mouse6d-lissajous?frames=60'";
  // Unpaced: frame k stamped k / 60 s after the first frame was read, read far faster.
  const std::string c =
      tracker + " --camera-id cam1 --source 'synthetic:mouse6d-lissajous?fps=0&frames=60'";
  const auto r =
      testing::run_command("sh -c " + quote(fuse + " & f=$!; sleep 1.5; " + b + " & b=$!; " + a +
                                            "; wait $b; sleep 1; " + c + "; wait $f"),
                           dir);
  const std::string err = testing::slurp(dir / "fuse.err");
  ASSERT_EQ(r.code, 0) << r.err << err;
  std::printf("%s", err.c_str());

  // cam0's observations by stamp, its single-view pose in the room: R0 p + t0.
  const Eigen::Quaterniond q0(std::cos(half), 0, std::sin(half), 0);
  const Eigen::Vector3d t0(0.1, -0.05, -0.2);
  std::map<std::int64_t, std::pair<Eigen::Quaterniond, Eigen::Vector3d>> expected;
  for (const auto& j : read_jsonl(dir / "cam0.jsonl"))
    if (j["topic"] == "observation6" && j["state"] == "tracking") {
      const auto& q = j["quaternion_wxyz"];
      const auto& p = j["position_m"];
      expected[j["stamp_ns"]] = {q0 * Eigen::Quaterniond(q[0], q[1], q[2], q[3]),
                                 q0 * Eigen::Vector3d(p[0], p[1], p[2]) + t0};
    }
  int tracking = 0, matched = 0, lost_after = 0, status_cam0 = 0;
  double worst_mm = 0, worst_deg = 0;
  for (const auto& j : read_jsonl(dir / "fused.jsonl")) {
    if (j["topic"] == "status") {
      EXPECT_EQ(j["device"], "mouse6d-fused");
      status_cam0 += j["message"] == "cameras cam0";
      continue;
    }
    ASSERT_EQ(j["topic"], "pose6");
    ASSERT_EQ(j["device"], "mouse6d-fused");
    if (j["state"] != "tracking") {
      lost_after += tracking > 0;
      continue;
    }
    ++tracking;
    const auto it = expected.find(j["stamp_ns"]);
    if (it == expected.end()) continue;
    ++matched;
    const auto& p = j["position_m"];
    const auto& q = j["quaternion_wxyz"];
    worst_mm =
        std::max(worst_mm, 1e3 * (Eigen::Vector3d(p[0], p[1], p[2]) - it->second.second).norm());
    worst_deg = std::max(
        worst_deg, Eigen::Quaterniond(q[0], q[1], q[2], q[3]).angularDistance(it->second.first) *
                       180 / std::numbers::pi);
  }
  std::printf(
      "cam0: %zu tracking observations, %d fused poses (%d at its stamps), worst %.5f mm "
      "%.5f deg from its own pose through the rig; %d status 'cameras cam0'\n",
      expected.size(), tracking, matched, worst_mm, worst_deg, status_cam0);
  EXPECT_GE(matched, static_cast<int>(expected.size() * 8 / 10));  // best effort on loopback
  // One camera: the same points as the tracker's own solve, the same pose within noise.
  EXPECT_LT(worst_mm, 0.1);
  EXPECT_LT(worst_deg, 0.05);
  EXPECT_GE(status_cam0, 1);
  EXPECT_GE(lost_after, 1);  // cam0 gone: the device lost, no pose invented
  EXPECT_EQ(count(err, "camera 'cam9' is not in the rig (cam0, cam1)"), 1u);
  EXPECT_GE(count(err, "the device is lost"), 1u);
  EXPECT_EQ(count(err, "camera 'cam1': capture stamp"), 1u);
  EXPECT_NE(err.find("ahead of this machine's monotonic clock"), std::string::npos);
  EXPECT_NE(err.find(" of cameras not in the rig"), std::string::npos);
  EXPECT_NE(err.find("stamps refused: "), std::string::npos);
  EXPECT_NE(err.find("arrival -> published median "), std::string::npos);
  std::filesystem::remove_all(dir);
}

// Another machine's monotonic clock: a time namespace whose CLOCK_MONOTONIC is 2 s ahead of
// this one's (unshare -T), the command run in it; empty when the machine cannot make one.
std::string other_machines_clock() {
  const int probe = std::system("unshare -T --monotonic 2 --fork true >/dev/null 2>&1");
  return probe == 0 ? "unshare -T --monotonic 2 --fork " : "";
}

struct ClockRun {
  std::string err;
  std::map<std::string, int> contributions;  // from the closing line: "cam0 in N"
};

// vg-fuse (--clock `fuse_clock`) on a three-camera rig for 6 s, fed by the trackers `cams`
// (camera id, "PREFIX|OPTIONS": the command the tracker runs under and its extra options), all
// on the paced synthetic camera for 2 s.
ClockRun run_clocks(const std::filesystem::path& dir, const std::string& fuse_clock,
                    const std::vector<std::pair<std::string, std::string>>& cams) {
  const char* domain_env = std::getenv("VG_TEST_DOMAIN");
  const std::string domain = domain_env ? domain_env : std::to_string(VG_TEST_DOMAIN_DEFAULT);
  {
    std::ofstream rig(dir / "rig.yaml");
    rig << "frame: room\ncameras:\n";
    // One place for all three: each tracker renders the same view, so their views agree.
    for (int k = 0; k < 3; ++k)
      rig << "  - id: cam" << k
          << "\n    position_m: [0, 0, 0]\n    quaternion_wxyz: [1, 0, 0, 0]\n";
  }
  std::string script = std::string(VG_FUSE_EXE) + " --domain " + domain + " --rig " +
                       quote((dir / "rig.yaml").string()) + " --clock " + fuse_clock +
                       " --duration 6 2>" + quote((dir / "fuse.err").string()) +
                       " & f=$!; sleep 1.5; ";
  for (const auto& [id, how] : cams) {
    const auto space = how.find('|');
    script += how.substr(0, space) + VG_TRACKER_EXE + " --mode mouse6d --fov 37 --quiet --domain " +
              domain + " --publish-observations --camera-id " + id + " " + how.substr(space + 1) +
              " --source 'synthetic:mouse6d-lissajous?frames=120' & ";
  }
  script += "wait";
  const auto r = testing::run_command("sh -c " + quote(script), dir);
  ClockRun out;
  out.err = testing::slurp(dir / "fuse.err");
  EXPECT_EQ(r.code, 0) << r.err << out.err;
  std::printf("%s", out.err.c_str());
  for (int k = 0; k < 3; ++k) {
    const std::string key = "cam" + std::to_string(k) + " in ";
    const auto p = out.err.rfind(key);
    out.contributions[key.substr(0, 4)] =
        p == std::string::npos ? 0 : std::atoi(out.err.c_str() + p + key.size());
  }
  return out;
}

// On the monotonic clock (one machine), a tracker on another machine's monotonic clock is refused
// and reported; on CLOCK_REALTIME (--clock realtime, kept in step across machines) the same
// tracker is fused, and one left on its monotonic clock is refused as behind.
TEST(FusionDds, StampsOnAnotherMachinesClockAreRefusedAndTheRealtimeClockFusesThem) {
  const std::string elsewhere = other_machines_clock();
  if (elsewhere.empty()) GTEST_SKIP() << "no time namespace here (unshare -T): needs root";
  const auto dir = testing::scratch_dir_for_test("vg-fusion-clock");
  const ClockRun mono = run_clocks(dir, "monotonic", {{"cam0", "|"}, {"cam1", elsewhere + "|"}});
  EXPECT_GT(mono.contributions.at("cam0"), 30);
  EXPECT_EQ(mono.contributions.at("cam1"), 0);
  EXPECT_EQ(count(mono.err, "camera 'cam1': capture stamp "), 1u);
  EXPECT_NE(mono.err.find(" ahead of this machine's monotonic clock"), std::string::npos);
  const ClockRun real = run_clocks(
      dir, "realtime",
      {{"cam0", "|--clock realtime"}, {"cam1", elsewhere + "|--clock realtime"}, {"cam2", "|"}});
  EXPECT_GT(real.contributions.at("cam0"), 30);
  EXPECT_GT(real.contributions.at("cam1"), 30);  // its other monotonic clock does not matter
  EXPECT_EQ(real.contributions.at("cam2"), 0);
  EXPECT_EQ(count(real.err, "camera 'cam2': capture stamp "), 1u);
  EXPECT_NE(real.err.find(" behind this machine's realtime clock"), std::string::npos);
  EXPECT_EQ(count(real.err, "camera 'cam1': capture stamp "), 0u);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace vg::app
