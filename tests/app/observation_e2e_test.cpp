// vg-tracker --publish-observations: what the camera saw (vg/observation6) is consistent with
// the pose it published (the single-view pose reprojects onto the points) and with the
// synthetic camera's truth (the points are the LEDs' true image positions, the lens undone).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include <nlohmann/json.hpp>

#include "jsonl_lines.hpp"
#include "run_command.hpp"
#include "vg/camera/camera_file.hpp"
#include "vg/identify/pattern.hpp"

namespace vg::app {
namespace {

using nlohmann::json;
using testing::quote;
using testing::read_jsonl;
using testing::run_command;

// x/z, y/z of R m + t for the pose of a JSONL line (quaternion w x y z).
std::array<double, 2> reproject(const json& pose_line, const std::array<double, 3>& m) {
  const auto q = pose_line["quaternion_wxyz"].get<std::array<double, 4>>();
  const auto t = pose_line["position_m"].get<std::array<double, 3>>();
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  const double r[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
                          {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
                          {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}};
  double p[3];
  for (int i = 0; i < 3; ++i) p[i] = r[i][0] * m[0] + r[i][1] * m[1] + r[i][2] * m[2] + t[i];
  return {p[0] / p[2], p[1] / p[2]};
}

struct Figures {
  int observations{0}, tracking{0}, points{0};
  double sum_sq_px{0}, worst_px{0};  // reprojection of the single-view pose
  double sum_sq_chi{0};              // the same in units of each point's sigma
  double worst_truth_px{0};          // the points against the true LED positions
  double min_sigma_px{1e9}, max_sigma_px{0};
};

TEST(ObservationE2E, ObservationsAgreeWithThePosesAndTheTruth) {
  const auto dir = testing::scratch_dir_for_test("vg-observation-e2e");
  const auto frames = dir / "frames";
  const auto made = run_command(std::string(VG_SYNTH_EXE) +
                                    " --scene mouse6d-lissajous --k1 -0.2 --frames 120 -q --out " +
                                    quote(frames.string()),
                                dir);
  ASSERT_EQ(made.code, 0) << made.err;
  const auto rec = dir / "r.jsonl";
  const auto r =
      run_command(std::string(VG_TRACKER_EXE) + " --mode mouse6d --source " +
                      quote((frames / "%05d.png").string()) + " --camera " +
                      quote((frames / "camera.yaml").string()) +
                      " --filter none --publish-observations --camera-id cam-left --no-dds --quiet "
                      "--record " +
                      quote(rec.string()),
                  dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const camera::CameraModel cam = camera::read_camera_file((frames / "camera.yaml").string());
  const identify::Pattern pattern = identify::default_pattern();
  std::map<std::int64_t, json> truth, poses;
  for (const auto& t : read_jsonl(frames / "truth.jsonl")) truth[t["frame"]] = t;
  std::vector<json> observations;
  for (const auto& j : read_jsonl(rec)) {
    if (j["topic"] == "pose6") poses[j["frame"]] = j;
    if (j["topic"] == "observation6") observations.push_back(j);
  }
  Figures f;
  const double focal = cam.mean_focal_px();
  for (const auto& o : observations) {
    ++f.observations;
    EXPECT_EQ(o["camera"], "cam-left");
    EXPECT_EQ(o["device"], "mouse6d");
    const json& pose = poses.at(o["frame"]);
    EXPECT_EQ(o["state"], pose["state"]) << o.dump();
    EXPECT_EQ(o["stamp_ns"], pose["stamp_ns"]);
    if (o["state"] != "tracking") continue;
    ++f.tracking;
    EXPECT_EQ(o["position_m"],
              pose["position_m"]);  // --filter none: the published pose is the raw one
    EXPECT_EQ(o["points"].size(), pose["leds"].get<std::size_t>());
    std::map<std::string, std::array<double, 2>> true_uv;
    for (const auto& led : truth.at(o["frame"])["leds"])
      true_uv[led["name"]] = led["uv"].get<std::array<double, 2>>();
    for (const auto& p : o["points"]) {
      ++f.points;
      const auto n = p["normalised"].get<std::array<double, 2>>();
      const auto m = p["model_m"].get<std::array<double, 3>>();
      const auto back = reproject(o, m);
      const double res = std::hypot(back[0] - n[0], back[1] - n[1]);
      const double sigma = p["sigma"].get<double>();
      f.sum_sq_px += res * res * focal * focal;
      f.worst_px = std::max(f.worst_px, res * focal);
      f.sum_sq_chi += res * res / (sigma * sigma) / 2;  // two coordinates
      f.min_sigma_px = std::min(f.min_sigma_px, sigma * focal);
      f.max_sigma_px = std::max(f.max_sigma_px, sigma * focal);
      const auto& led = pattern.leds().at(p["led"].get<std::size_t>());
      EXPECT_NEAR(m[0], led.position_m.x, 1e-12);
      EXPECT_NEAR(m[1], led.position_m.y, 1e-12);
      const Eigen::Vector2d px = cam.distort(Eigen::Vector2d(n[0], n[1]));
      const auto uv = true_uv.at(std::string(led.name));
      f.worst_truth_px = std::max(f.worst_truth_px, std::hypot(px.x() - uv[0], px.y() - uv[1]));
    }
  }
  const double rms_px = std::sqrt(f.sum_sq_px / std::max(1, f.points));
  const double rms_chi = std::sqrt(f.sum_sq_chi / std::max(1, f.points));
  std::printf(
      "observation6: %d samples, %d tracking, %d points; single-view pose reprojects with RMS "
      "%.4f px (worst %.4f px, RMS %.2f sigma); points vs truth worst %.4f px; sigma %.4f-%.4f "
      "px\n",
      f.observations, f.tracking, f.points, rms_px, f.worst_px, rms_chi, f.worst_truth_px,
      f.min_sigma_px, f.max_sigma_px);
  EXPECT_EQ(f.observations, 120);  // one per frame, as the poses
  EXPECT_GE(f.tracking, 100);
  EXPECT_LT(rms_px, 0.1);
  EXPECT_LT(f.worst_px, 0.3);
  // The sigmas bound the actual errors without being far larger (measured 0.25: the nominal
  // centroid sigma is the worst of docs/detect.md's tests, these spots are 7 px wide).
  EXPECT_LT(rms_chi, 2.0);
  EXPECT_GT(rms_chi, 0.1);
  EXPECT_LT(f.worst_truth_px, 0.3);
  EXPECT_GT(f.min_sigma_px, 0.03);  // kCentroidSigmaPx through the lens's local scale
  EXPECT_LT(f.max_sigma_px, 0.1);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace vg::app
