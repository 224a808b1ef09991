// The accuracy protocol of docs/design.md 7 (thesis Table 5.1: 25 positions x 3 depths around
// 30 cm, RX = RY = RZ = 20 deg) on projected LED points with 0.05 px gaussian noise, the
// thesis camera (640x480, 37 deg): auto-calibrated (the thesis's method, improved) against
// calibrated, on a k1 = -0.2 lens and a perfect lens — the comparison the thesis left as
// future work — with the error along X (the thesis's Figure 5.3).
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "synthetic_views.hpp"
#include "vg/pose6/autocal_pose_solver.hpp"
#include "vg/pose6/calibrated_pose_solver.hpp"
#include "vg/pose6/rotation.hpp"

namespace vg::pose6 {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kNoisePx = 0.05;
constexpr std::array<double, 3> kDepths{0.25, 0.30, 0.35};

// Worst absolute error per row: X, Y, Z (mm), RX, RY, RZ (deg), and the RMS of each.
struct Table {
  double worst_z_centred{0};  // the thesis's Z row: device centred in the image
  std::array<double, 6> worst{};
  std::array<double, 6> sum2{};
  int n{0};
  void add(const Pose6& pose, const testing::ProtocolPose& truth) {
    const Eigen::Vector3d dp = (pose.position_m - truth.translation) * 1e3;
    const Eigen::Vector3d true_euler = euler_xyz_from_rotation(truth.rotation) / kDeg;
    Eigen::Vector3d da = pose.euler_deg - true_euler;
    for (int k = 0; k < 3; ++k) da(k) = std::remainder(da(k), 360.0);
    const std::array<double, 6> e{dp.x(), dp.y(), dp.z(), da.x(), da.y(), da.z()};
    for (std::size_t k = 0; k < 6; ++k) {
      worst[k] = std::max(worst[k], std::abs(e[k]));
      sum2[k] += e[k] * e[k];
    }
    if (std::abs(truth.translation.x()) < 1e-9 && std::abs(truth.translation.y()) < 1e-9) {
      worst_z_centred = std::max(worst_z_centred, std::abs(e[2]));
    }
    ++n;
  }
  [[nodiscard]] double rms(std::size_t k) const { return std::sqrt(sum2[k] / n); }
};

enum class Mode { Calibrated, Autocal };

struct ProtocolRun {
  Table table;
  double focal_error{0};
  std::vector<std::array<double, 3>> x_series;  // true X (mm), X error (mm), RX error (deg)
};

ProtocolRun run(Mode mode, double k1, std::uint32_t seed) {
  const auto synth = testing::SyntheticCamera::thesis(k1);
  std::mt19937 rng(seed);
  CalibratedPoseSolver calibrated(synth.model());
  auto autocal_options = AutocalPoseSolver::options_for_image(synth.width, synth.height);
  // VG_CENTRE_R overrides the centre weighting radius of the focal estimate (0: off).
  if (const char* r = std::getenv("VG_CENTRE_R")) {
    autocal_options.focal.centre_weight_radius_px = std::atof(r);
  }
  AutocalPoseSolver autocal(autocal_options);
  auto solve = [&](const Correspondences& c) {
    return mode == Mode::Calibrated ? calibrated.solve(c) : autocal.solve(c);
  };
  // The thesis's method uses the four corners; the calibrated one uses all LEDs seen.
  const bool interior = mode == Mode::Calibrated;
  ProtocolRun out;
  // Auto-calibration: a first pass over the poses lets the focal estimate converge.
  const int measured_pass = mode == Mode::Calibrated ? 0 : 1;
  for (int pass = 0; pass <= measured_pass; ++pass) {
    for (double z : kDepths) {
      for (const auto& p : testing::protocol_poses(synth, z, 20)) {
        const auto pose =
            solve(testing::pattern_view(synth, p.rotation, p.translation, kNoisePx, rng, interior));
        EXPECT_TRUE(pose.ok()) << pose.error();
        if (!pose || pass != measured_pass) continue;
        out.table.add(*pose, p);
        if (z == 0.30 && std::abs(p.translation.y()) < 1e-9) {
          const Eigen::Vector3d true_euler = euler_xyz_from_rotation(p.rotation) / kDeg;
          out.x_series.push_back({p.translation.x() * 1e3,
                                  (pose->position_m.x() - p.translation.x()) * 1e3,
                                  pose->euler_deg.x() - true_euler.x()});
        }
      }
    }
  }
  if (mode == Mode::Autocal) {
    const auto f = autocal.focal().estimate();
    EXPECT_TRUE(f.has_value());
    if (f) out.focal_error = f->fu / synth.focal_px() - 1;
  }
  return out;
}

void print_row(const char* name, const ProtocolRun& r) {
  const auto& t = r.table;
  std::printf(
      "| %s | %.3f / %.3f | %.3f / %.3f | %.3f | %.3f / %.3f | %.3f / %.3f | %.3f / %.3f | "
      "%.3f / %.3f |\n",
      name, t.worst[0], t.rms(0), t.worst[1], t.rms(1), t.worst_z_centred, t.worst[2], t.rms(2),
      t.worst[3], t.rms(3), t.worst[4], t.rms(4), t.worst[5], t.rms(5));
}

TEST(Protocol, AutocalibratedAgainstCalibrated) {
  const ProtocolRun calibrated_distorted = run(Mode::Calibrated, -0.2, 1);
  const ProtocolRun autocal_distorted = run(Mode::Autocal, -0.2, 2);
  const ProtocolRun calibrated_perfect = run(Mode::Calibrated, 0.0, 3);
  const ProtocolRun autocal_perfect = run(Mode::Autocal, 0.0, 4);

  std::printf("\nProtocol at Z = 25/30/35 cm, RX = RY = RZ = 20 deg, 0.05 px: worst / RMS error\n");
  std::printf(
      "| mode, lens | X (mm) | Y (mm) | Z centred (mm) | Z all (mm) | RX (deg) | RY (deg) | RZ "
      "(deg) |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  std::printf("| thesis Table 5.1 (worst) | 6 | 3 | 8 | | 11 | 11 | 3 |\n");
  print_row("calibrated, k1 = -0.2", calibrated_distorted);
  print_row("auto-calibrated, k1 = -0.2", autocal_distorted);
  print_row("calibrated, perfect lens", calibrated_perfect);
  print_row("auto-calibrated, perfect lens", autocal_perfect);
  std::printf("focal estimate error: k1 = -0.2: %+.2f%%, perfect lens: %+.3f%%\n",
              100 * autocal_distorted.focal_error, 100 * autocal_perfect.focal_error);

  std::printf("\nError along X at Z = 30 cm, Y = 0 (thesis Figure 5.3), k1 = -0.2\n");
  std::printf(
      "| X (mm) | auto-cal X error (mm) | calibrated X error (mm) | auto-cal RX error (deg) | "
      "calibrated RX error (deg) |\n|---|---|---|---|---|\n");
  ASSERT_EQ(autocal_distorted.x_series.size(), calibrated_distorted.x_series.size());
  ASSERT_EQ(autocal_distorted.x_series.size(), 5u);
  for (std::size_t i = 0; i < autocal_distorted.x_series.size(); ++i) {
    const auto& a = autocal_distorted.x_series[i];
    const auto& c = calibrated_distorted.x_series[i];
    std::printf("| %.1f | %+.3f | %+.3f | %+.3f | %+.3f |\n", a[0], a[1], c[1], a[2], c[2]);
  }

  // Calibrated: within 0.2 mm and 0.2 deg, except Z over the whole grid, which is
  // noise-limited at about 0.2 mm at 35 cm with 0.05 px (the LM pose is the maximum-
  // likelihood one): 0.3 mm there.
  const std::array<double, 6> thesis{6, 3, 8, 11, 11, 3};
  for (std::size_t k = 0; k < 6; ++k) {
    EXPECT_LT(calibrated_distorted.table.worst[k], k == 2 ? 0.3 : 0.2) << "row " << k;
    EXPECT_LT(autocal_perfect.table.worst[k], 2.0) << "row " << k;
    // Auto-calibrated on the k1 = -0.2 lens: better than the thesis on each of its rows (its
    // Z row is for a centred device; over the whole grid distortion costs more, see docs).
    if (k != 2) {
      EXPECT_LT(autocal_distorted.table.worst[k], thesis[k]) << "row " << k;
    }
  }
  EXPECT_LT(autocal_distorted.table.worst_z_centred, thesis[2]);
  EXPECT_LT(calibrated_distorted.table.worst_z_centred, 0.2);
}

}  // namespace
}  // namespace vg::pose6
