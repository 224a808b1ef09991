// The fusion end to end on rendered frames: vg-synth --rig 2 renders one 6-DOF device from two
// cameras 75 degrees apart 0.7 m from it (lenses k1 = -0.2 and -0.1, each with its camera file),
// one vg-tracker per camera records its observations (vg/observation6) with the frames' capture
// stamps, vg-fuse fuses the records (--replay: the node's code without DDS) in the rig vg-synth
// rendered; every pose against world-truth.jsonl: the fused worst position error along each
// camera's line of sight against the better single camera's along its own, the angles against
// the best single camera's. docs/fusion.md, "Accuracy".
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <numbers>

#include <unistd.h>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "../app/jsonl_lines.hpp"
#include "../app/rig_records.hpp"
#include "../app/run_command.hpp"
#include "vg/camera/rig_file.hpp"

namespace vg::app {
namespace {

using nlohmann::json;
using testing::quote;
using testing::read_jsonl;
using testing::run_command;

struct Pose {
  Eigen::Quaterniond q;
  Eigen::Vector3d t;
};

Pose pose_of(const json& position, const json& quaternion) {
  return {Eigen::Quaterniond(quaternion[0].get<double>(), quaternion[1].get<double>(),
                             quaternion[2].get<double>(), quaternion[3].get<double>())
              .normalized(),
          Eigen::Vector3d(position[0].get<double>(), position[1].get<double>(),
                          position[2].get<double>())};
}

double angle_deg(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return a.angularDistance(b) * 180.0 / std::numbers::pi;
}

// Fuses the records with `options`, compares with the truth, prints the figures and asserts
// the goal of docs/fusion.md.
void compare(const std::filesystem::path& dir, const std::string& options) {
  const auto fused_path =
      dir / ("fused" + std::to_string(std::hash<std::string>{}(options)) + ".jsonl");
  const auto r = run_command(std::string(VG_FUSE_EXE) + " --rig " +
                                 quote((dir / "rig" / "rig.yaml").string()) + " --replay " +
                                 quote((dir / "cam0.jsonl").string()) + " " +
                                 quote((dir / "cam1.jsonl").string()) + " --record " +
                                 quote(fused_path.string()) + options,
                             dir);
  ASSERT_EQ(r.code, 0) << r.err;
  std::printf("%s", r.err.c_str());
  const camera::RigFile rig = camera::read_rig_file((dir / "rig" / "rig.yaml").string());
  std::map<std::int64_t, Pose> truth;
  for (const auto& j : read_jsonl(dir / "rig" / "world-truth.jsonl"))
    truth[j["stamp_ns"].get<std::int64_t>()] =
        pose_of(j["pose"]["position_m"], j["pose"]["quaternion_wxyz"]);
  // Per stamp: the single cameras' poses in the world (their observations through the rig),
  // the fused poses: the first (the other camera's view a frame old, predicted) and the last.
  std::map<std::int64_t, std::map<std::string, Pose>> single;
  for (int k = 0; k < 2; ++k) {
    const std::string id = "cam" + std::to_string(k);
    const camera::RigCameraPose& c = *rig.find(id);
    const Eigen::Quaterniond qc(c.rotation);
    for (const auto& j : read_jsonl(dir / (id + ".jsonl")))
      if (j["topic"] == "observation6" && j["state"] == "tracking") {
        const Pose p = pose_of(j["position_m"], j["quaternion_wxyz"]);
        single[j["stamp_ns"].get<std::int64_t>()][id] = {qc * p.q, c.rotation * p.t + c.position_m};
      }
  }
  std::map<std::int64_t, Pose> first, last;
  int fused = 0;
  for (const auto& j : read_jsonl(fused_path)) {
    if (j["topic"] != "pose6") continue;
    ASSERT_EQ(j["device"], "mouse6d-fused");
    ASSERT_EQ(j["state"], "tracking") << j.dump();
    const auto t = j["stamp_ns"].get<std::int64_t>();
    const Pose p = pose_of(j["position_m"], j["quaternion_wxyz"]);
    first.try_emplace(t, p);
    last[t] = p;
    ++fused;
  }
  ASSERT_EQ(truth.size(), 300u);
  EXPECT_EQ(last.size(), 300u);  // every frame fused
  EXPECT_EQ(fused, 600);         // one fused pose per observation
  // Errors along each camera's line of sight (camera -> true device), worst over the path.
  double worst_single_los[2] = {0, 0}, worst_single_deg[2] = {0, 0};
  double worst_fused_los[2] = {0, 0}, worst_first_los[2] = {0, 0};
  double worst_fused_deg = 0, worst_first_deg = 0, worst_fused_mm = 0;
  int compared = 0;
  for (const auto& [t, tr] : truth) {
    const auto s = single.find(t);
    const auto f = last.find(t);
    if (s == single.end() || s->second.size() < 2 || f == last.end()) continue;
    ++compared;
    for (int k = 0; k < 2; ++k) {
      const std::string id = "cam" + std::to_string(k);
      const Eigen::Vector3d los = (tr.t - rig.find(id)->position_m).normalized();
      const Pose& sp = s->second.at(id);
      worst_single_los[k] = std::max(worst_single_los[k], std::abs(los.dot(sp.t - tr.t)));
      worst_single_deg[k] = std::max(worst_single_deg[k], angle_deg(sp.q, tr.q));
      worst_fused_los[k] = std::max(worst_fused_los[k], std::abs(los.dot(f->second.t - tr.t)));
      worst_first_los[k] = std::max(worst_first_los[k], std::abs(los.dot(first.at(t).t - tr.t)));
    }
    worst_fused_deg = std::max(worst_fused_deg, angle_deg(f->second.q, tr.q));
    worst_first_deg = std::max(worst_first_deg, angle_deg(first.at(t).q, tr.q));
    worst_fused_mm = std::max(worst_fused_mm, 1e3 * (f->second.t - tr.t).norm());
  }
  const int better = worst_single_los[0] <= worst_single_los[1] ? 0 : 1;
  std::printf(
      "vg-fuse%s: %d frames; worst error along the line of sight: cam0 alone %.4f mm, cam1 alone "
      "%.4f mm; "
      "fused along cam0's %.4f mm, along cam1's %.4f mm (better single / fused worst: %.1fx); "
      "fused 3-D worst %.4f mm\n"
      "worst angle: cam0 alone %.4f deg, cam1 alone %.4f deg, fused %.4f deg\n"
      "fused with the other camera a frame old (predicted): along cam0's %.4f mm, cam1's %.4f "
      "mm, angle %.4f deg\n",
      options.c_str(), compared, 1e3 * worst_single_los[0], 1e3 * worst_single_los[1],
      1e3 * worst_fused_los[0], 1e3 * worst_fused_los[1],
      worst_single_los[better] / std::max(worst_fused_los[0], worst_fused_los[1]), worst_fused_mm,
      worst_single_deg[0], worst_single_deg[1], worst_fused_deg, 1e3 * worst_first_los[0],
      1e3 * worst_first_los[1], worst_first_deg);
  EXPECT_GE(compared, 280);  // frames where both trackers track (291 of 300 in one run)
  // The goal (docs/fusion.md): along every camera's line of sight, at most a third of the
  // better single camera's worst along its own; angles no worse than the best single camera.
  for (int k = 0; k < 2; ++k) EXPECT_LT(worst_fused_los[k], worst_single_los[better] / 3) << k;
  EXPECT_LE(worst_fused_deg, std::min(worst_single_deg[0], worst_single_deg[1]));
}

class FusionAccuracyE2E : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::filesystem::path(std::filesystem::temp_directory_path() /
                                     ("vg-fusion-e2e-" + std::to_string(::getpid())));
    // Empty: a folder an earlier process of this PID left would make vg-synth refuse to write.
    // (scratch_dir_for_test needs a running test, which a suite's set-up has not.)
    std::filesystem::remove_all(*dir_);
    std::filesystem::create_directories(*dir_);
    ASSERT_TRUE(testing::render_and_track(*dir_, 2,
                                          "--rig-spread 60 --rig-distance 0.7 --frames 300", true));
  }
  static void TearDownTestSuite() {
    std::filesystem::remove_all(*dir_);
    delete dir_;
  }
  static std::filesystem::path* dir_;
};
std::filesystem::path* FusionAccuracyE2E::dir_ = nullptr;

TEST_F(FusionAccuracyE2E, TwoCamerasCutTheLineOfSightErrorToUnderAThird) { compare(*dir_, ""); }

// The same without fading the hand-overs' differences: the solve alone (the fade's cost near
// the hand-overs is the difference, docs/fusion.md).
TEST_F(FusionAccuracyE2E, WithoutTheHandOverFadeTheGoalHoldsToo) {
  compare(*dir_, " --handover-ms 0");
}

}  // namespace
}  // namespace vg::app
