// Hand-overs end to end: vg-synth --rig 2 hides the device from cam1 in frames 60-140 and from
// cam0 in frames 200-250 (--rig-hide), one vg-tracker per camera, vg-fuse --replay: every frame
// where at least one tracker tracks has a fused pose, and the fused position error does not
// change by more than 1 mm from one frame to the next at a hand-over (docs/fusion.md,
// "Hand-overs").
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include <unistd.h>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "../app/jsonl_lines.hpp"
#include "../app/rig_records.hpp"
#include "../app/run_command.hpp"

namespace vg::app {
namespace {

using nlohmann::json;
using testing::quote;
using testing::read_jsonl;
using testing::run_command;

Eigen::Vector3d vec(const json& a) {
  return {a[0].get<double>(), a[1].get<double>(), a[2].get<double>()};
}

TEST(FusionOcclusionE2E, EveryFrameSeenByOneCameraIsFusedWithoutAJumpAtTheHandOvers) {
  const auto dir = testing::scratch_dir_for_test("vg-fusion-occlusion");
  ASSERT_TRUE(testing::render_and_track(dir, 2,
                                        "--rig-spread 60 --rig-distance 0.7 --frames 300 "
                                        "--rig-hide cam1:60-140 --rig-hide cam0:200-250",
                                        true));
  // Per stamp, the cameras whose tracker tracks the device.
  std::map<std::int64_t, std::set<std::string>> seen;
  for (int k = 0; k < 2; ++k) {
    const std::string id = "cam" + std::to_string(k);
    for (const auto& j : read_jsonl(dir / (id + ".jsonl")))
      if (j["topic"] == "observation6") {
        auto& s = seen[j["stamp_ns"].get<std::int64_t>()];
        if (j["state"] == "tracking") s.insert(id);
        // The hidden spans are not seen.
        const auto f = j["frame"].get<std::int64_t>();
        if ((k == 1 && f >= 60 && f <= 140) || (k == 0 && f >= 200 && f <= 250)) {
          EXPECT_NE(j["state"], "tracking") << id << " frame " << f;
        }
      }
  }
  const auto r = run_command(std::string(VG_FUSE_EXE) + " --rig " +
                                 quote((dir / "rig" / "rig.yaml").string()) + " --replay " +
                                 quote((dir / "cam0.jsonl").string()) + " " +
                                 quote((dir / "cam1.jsonl").string()) + " --record " +
                                 quote((dir / "fused.jsonl").string()),
                             dir);
  ASSERT_EQ(r.code, 0) << r.err;
  std::printf("%s", r.err.c_str());
  std::map<std::int64_t, Eigen::Vector3d> truth;
  for (const auto& j : read_jsonl(dir / "rig" / "world-truth.jsonl"))
    truth[j["stamp_ns"].get<std::int64_t>()] = vec(j["pose"]["position_m"]);
  std::map<std::int64_t, json> last;  // the fused pose after both cameras' observations
  for (const auto& j : read_jsonl(dir / "fused.jsonl"))
    if (j["topic"] == "pose6") last[j["stamp_ns"].get<std::int64_t>()] = j;
  int seen_frames = 0, fused_frames = 0, handovers = 0;
  double worst_jump = 0, worst_handover_jump = 0, worst_error = 0;
  Eigen::Vector3d previous = Eigen::Vector3d::Zero();
  bool have_previous = false;
  std::set<std::string> previous_cameras;
  for (const auto& [t, cams] : seen) {
    const auto f = last.find(t);
    if (cams.empty()) {
      have_previous = false;
      continue;
    }
    ++seen_frames;
    if (f == last.end() || f->second["state"] != "tracking") {
      ADD_FAILURE() << "no fused pose at stamp " << t << " seen by " << cams.size();
      have_previous = false;
      continue;
    }
    ++fused_frames;
    const Eigen::Vector3d error = vec(f->second["position_m"]) - truth.at(t);
    worst_error = std::max(worst_error, error.norm());
    if (have_previous) {
      const double jump = (error - previous).norm();
      worst_jump = std::max(worst_jump, jump);
      if (cams != previous_cameras) {
        ++handovers;
        worst_handover_jump = std::max(worst_handover_jump, jump);
      }
    }
    previous = error;
    have_previous = true;
    previous_cameras = cams;
  }
  std::printf(
      "%d frames seen by a camera, %d fused; %d hand-overs, largest change of the "
      "position error between frames %.4f mm at a hand-over, %.4f mm anywhere; worst "
      "error %.4f mm\n",
      seen_frames, fused_frames, handovers, 1e3 * worst_handover_jump, 1e3 * worst_jump,
      1e3 * worst_error);
  EXPECT_EQ(fused_frames, seen_frames);
  EXPECT_GE(seen_frames, 290);
  EXPECT_GE(handovers, 4);  // out and back for each camera
  EXPECT_LT(worst_handover_jump, 1e-3);
  EXPECT_LT(worst_jump, 1e-3);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace vg::app
