// Live fusion over DDS on rendered cameras: two vg-tracker processes, each on one camera of a rig
// (synthetic:mouse6d-lissajous?rig=RIG&camera=camK, paced, the script on the capture clock),
// cam0 at 60 fps and cam1 at 50 fps, so their capture stamps never line up; vg-fuse fuses their
// vg/observation6 as they arrive. Every fused pose against the script at its stamp: the older
// camera's view is carried to the newer stamp by the fuser's motion prediction, which must cost
// far less than the device's motion over that age (what taking it as still would cost).
// docs/fusion.md, "Accuracy".
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <vector>

#include <unistd.h>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "../app/jsonl_lines.hpp"
#include "../app/run_command.hpp"
#include "vg/camera/rig_file.hpp"
#include "vg/synth/rig.hpp"
#include "vg/synth/synthetic_camera.hpp"

namespace vg::app {
namespace {

using nlohmann::json;
using testing::quote;
using testing::read_jsonl;

Eigen::Vector3d vec(const json& p) {
  return {p[0].get<double>(), p[1].get<double>(), p[2].get<double>()};
}

Eigen::Quaterniond quat(const json& q) {
  return Eigen::Quaterniond(q[0].get<double>(), q[1].get<double>(), q[2].get<double>(),
                            q[3].get<double>())
      .normalized();
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
}

struct Observation {
  int points{0};
  Eigen::Vector3d world_t;  // its single-view position through the rig
};

TEST(FusionLive, TwoPacedTrackersOnRigCamerasFuseAtUnalignedStampsThroughTheMotion) {
  const char* domain_env = std::getenv("VG_TEST_DOMAIN");
  const std::string domain = domain_env ? domain_env : std::to_string(VG_TEST_DOMAIN_DEFAULT);
  const auto dir = testing::scratch_dir_for_test("vg-fusion-live");
  const auto rig_dir = dir / "rig";
  const auto made = testing::run_command(
      std::string(VG_SYNTH_EXE) + " --scene mouse6d-lissajous --rig 2 --rig-spread 75 " +
          "--truth-only --frames 1 -q --out " + quote(rig_dir.string()),
      dir);
  ASSERT_EQ(made.code, 0) << made.err;
  const std::string rig = (rig_dir / "rig.yaml").string();
  const auto tracker = [&](const std::string& id, int fps) {
    return std::string(VG_TRACKER_EXE) + " --mode mouse6d --filter none --quiet --domain " +
           domain + " --camera " + quote((rig_dir / id / "camera.yaml").string()) + " --source " +
           quote("synthetic:mouse6d-lissajous?rig=" + rig + "&camera=" + id +
                 "&fps=" + std::to_string(fps)) +
           " --publish-observations --camera-id " + id + " --duration 6 --record " +
           quote((dir / (id + ".jsonl")).string()) + " 2>" + quote((dir / (id + ".err")).string());
  };
  const std::string fuse = std::string(VG_FUSE_EXE) + " --domain " + domain + " --rig " +
                           quote(rig) + " --duration 8.5 --record " +
                           quote((dir / "fused.jsonl").string()) + " 2>" +
                           quote((dir / "fuse.err").string());
  const auto r = testing::run_command(
      "sh -c " + quote(fuse + " & f=$!; sleep 1; " + tracker("cam0", 60) + " & a=$!; sleep 0.37; " +
                       tracker("cam1", 50) + "; wait $a; wait $f"),
      dir);
  const std::string err = testing::slurp(dir / "fuse.err");
  ASSERT_EQ(r.code, 0) << r.err << err << testing::slurp(dir / "cam0.err")
                       << testing::slurp(dir / "cam1.err");
  std::printf("%s", err.c_str());

  const camera::RigFile rig_file = camera::read_rig_file(rig);
  const synth::Scene world = synth::make_scene("mouse6d-lissajous");
  const auto truth = [&](std::int64_t stamp) {
    return world.motion.at(synth::clock_frame_time(world, stamp)).pose;
  };
  // Each camera's tracking observations by stamp.
  std::map<std::string, std::map<std::int64_t, Observation>> seen;
  for (const std::string id : {"cam0", "cam1"}) {
    const camera::RigCameraPose& c = *rig_file.find(id);
    for (const auto& j : read_jsonl(dir / (id + ".jsonl")))
      if (j["topic"] == "observation6" && j["state"] == "tracking")
        seen[id][j["stamp_ns"].get<std::int64_t>()] = {
            static_cast<int>(j["points"].size()), c.rotation * vec(j["position_m"]) + c.position_m};
  }
  ASSERT_GT(seen["cam0"].size(), 150u);
  ASSERT_GT(seen["cam1"].size(), 100u);
  // The cameras' stamps do not line up: from each cam1 stamp to the nearest cam0 stamp.
  std::vector<double> offset_ms;
  for (const auto& [t, o] : seen["cam1"]) {
    const auto& a = seen["cam0"];
    auto it = a.lower_bound(t);
    double best = 1e9;
    if (it != a.end()) best = static_cast<double>(it->first - t);
    if (it != a.begin()) best = std::min(best, static_cast<double>(t - std::prev(it)->first));
    offset_ms.push_back(best / 1e6);
  }
  // Fused poses: both cameras in (points of both), the other's view older; one camera alone.
  std::vector<double> both_mm, both_deg, still_mm, age_ms, single_mm;
  int tracking = 0, lost = 0;
  for (const auto& j : read_jsonl(dir / "fused.jsonl")) {
    if (j["topic"] != "pose6") continue;
    if (j["state"] != "tracking") {
      ++lost;
      continue;
    }
    ++tracking;
    const auto t = j["stamp_ns"].get<std::int64_t>();
    const synth::Pose tr = truth(t);
    const double error_mm = 1e3 * (vec(j["position_m"]) - tr.t).norm();
    const bool from0 = seen["cam0"].count(t) > 0;
    const auto& newer = seen[from0 ? "cam0" : "cam1"];
    const auto& other = seen[from0 ? "cam1" : "cam0"];
    if (!newer.count(t)) continue;
    auto it = other.upper_bound(t);
    const bool other_in = it != other.begin() && t - std::prev(it)->first <= 40'000'000 &&
                          j["leds"].get<int>() == newer.at(t).points + std::prev(it)->second.points;
    if (!other_in) {
      single_mm.push_back(error_mm);
      continue;
    }
    const std::int64_t c = std::prev(it)->first;
    if (c == t) continue;
    both_mm.push_back(error_mm);
    both_deg.push_back(quat(j["quaternion_wxyz"]).angularDistance(Eigen::Quaterniond(tr.R)) * 180 /
                       3.14159265358979323846);
    age_ms.push_back(static_cast<double>(t - c) / 1e6);
    still_mm.push_back(1e3 * (truth(c).t - tr.t).norm());
  }
  std::printf(
      "cam0 %zu, cam1 %zu tracking observations; cam1 to the nearest cam0 stamp: median %.2f ms "
      "(min %.2f, max %.2f)\n"
      "fused %d tracking, %d lost; with both cameras (the other's view older, median %.2f ms, "
      "p90 %.2f ms): %zu poses, error median %.3f mm, p90 %.3f mm, worst %.3f mm, angle p90 %.3f "
      "deg; the device's "
      "motion over that age (taken as still): median %.3f mm, p90 %.3f mm; one camera: %zu poses, "
      "median %.3f mm\n",
      seen["cam0"].size(), seen["cam1"].size(), percentile(offset_ms, 0.5),
      percentile(offset_ms, 0), percentile(offset_ms, 1.0), tracking, lost, percentile(age_ms, 0.5),
      percentile(age_ms, 0.9), both_mm.size(), percentile(both_mm, 0.5), percentile(both_mm, 0.9),
      percentile(both_mm, 1.0), percentile(both_deg, 0.9), percentile(still_mm, 0.5),
      percentile(still_mm, 0.9), single_mm.size(), percentile(single_mm, 0.5));
  EXPECT_GT(percentile(offset_ms, 0.5), 2.0);  // staggered: not one capture instant
  ASSERT_GT(both_mm.size(), 120u);
  EXPECT_GT(percentile(age_ms, 0.5), 4.0);
  // The prediction: the error of the fused pose a fraction of what the motion over the age is.
  EXPECT_LT(percentile(both_mm, 0.5), percentile(still_mm, 0.5) / 4);
  EXPECT_LT(percentile(both_mm, 0.9), 0.5);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace vg::app
