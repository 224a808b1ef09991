// The 6-DOF mouse in time and space on rendered frames (docs/protocol.md), reduced sweeps of
// `vg-measure mouse6d-dynamics`: thesis camera (640x480, 37 deg, read noise 2 DN, k1 = -0.2,
// calibrated), the tracker's 6-DOF processing and the default One Euro filter.
#include <cstdio>
#include <sstream>

#include <gtest/gtest.h>

#include "vg/protocol/mouse6d_dynamics_report.hpp"

namespace vg::protocol {
namespace {

TEST(Mouse6dDynamics, StaticJitterAt30cmFilteredBelowAHundredthOfAMillimetreAndDegree) {
  const Mouse6dSetup s;
  const Jitter6 j = measure_jitter6(s, default_jitter_cases().front(), 300, 120, {});
  std::printf("30 cm, 20/20/20: raw std %.4f mm %.4f deg, filtered %.4f mm %.4f deg\n",
              j.raw.worst_position_std_m() * 1e3, j.raw.worst_angle_std_deg(),
              j.filtered.worst_position_std_m() * 1e3, j.filtered.worst_angle_std_deg());
  EXPECT_EQ(j.frames, 300);
  EXPECT_EQ(j.lost, 0);
  // Issue 7's target for the filtered output: below 0.01 mm and 0.01 degree.
  EXPECT_LT(j.filtered.worst_position_std_m(), 0.01e-3);
  EXPECT_LT(j.filtered.worst_angle_std_deg(), 0.01);
  EXPECT_LT(j.filtered.worst_position_std_m(), 0.5 * j.raw.worst_position_std_m());
  EXPECT_LT(j.filtered.worst_angle_std_deg(), 0.5 * j.raw.worst_angle_std_deg());
  // Far below the thesis's 0.2 mm and 3 degrees even raw.
  EXPECT_LT(j.raw.worst_position_std_m(), 0.2e-3);
  EXPECT_LT(j.raw.worst_angle_std_deg(), 0.3);
}

TEST(Mouse6dDynamics, FilterLagAtHalfAMetrePerSecondAndThePrediction) {
  const Mouse6dSetup s;
  const LagSpec6 spec;
  const Lag6 plain = measure_lag6(s, spec, {});
  filter::OneEuroPoseParams ahead;
  ahead.prediction_s = 1.0 / 60;
  const Lag6 predicted = measure_lag6(s, spec, ahead);
  std::printf(
      "lag at 0.5 m/s: added mean %.2f mm worst %.2f mm, last %.2f mm; with 16.7 ms "
      "prediction: filtered behind truth mean %.2f mm, static jitter %.4f -> %.4f mm\n",
      plain.added_m.mean * 1e3, plain.added_m.worst * 1e3, plain.added_end_m * 1e3,
      predicted.filtered_behind_m.mean * 1e3, plain.static_jitter_std_m * 1e3,
      predicted.static_jitter_std_m * 1e3);
  EXPECT_EQ(plain.lost, 0);
  EXPECT_EQ(predicted.lost, 0);
  EXPECT_GT(plain.added_m.mean, 0.0);  // a low-pass is behind
  EXPECT_LT(plain.added_m.mean, 5e-3);
  EXPECT_LT(plain.added_end_m, 2e-3);
  // One frame of prediction puts the output ahead of the capture-time truth (it is meant to
  // compensate the latency downstream), at the price of more jitter at rest.
  EXPECT_LT(predicted.filtered_behind_m.mean, plain.filtered_behind_m.mean - 2e-3);
  EXPECT_GE(predicted.static_jitter_std_m, plain.static_jitter_std_m);
}

// Issue 15's target for the filter's defaults at 60 Hz: a 10 mm step of a resting device
// filtered within 0.1 mm of its new place in at most 150 ms, along each axis (Z, the noisiest,
// included).
TEST(Mouse6dDynamics, ATenMillimetreStepSettlesWithinATenthOfAMillimetreIn150ms) {
  const Mouse6dSetup s;
  for (int axis = 0; axis < 3; ++axis) {
    StepSpec6 spec;
    spec.step_m = Eigen::Vector3d::Zero();
    spec.step_m[axis] = 0.010;
    const Step6 st = measure_step6(s, spec, {});
    std::printf(
        "10 mm step along %c: settled within 0.1 mm after %.1f ms (%d frames), first "
        "frame %.2f mm off, raw spread %.3f mm\n",
        "XYZ"[axis], st.settle_s * 1e3, st.settle_frames, st.first_error_m * 1e3,
        st.raw_worst_m * 1e3);
    EXPECT_EQ(st.lost, 0);
    ASSERT_GE(st.settle_frames, 1) << "axis " << axis;  // a low-pass does not jump at once
    EXPECT_LE(st.settle_s, 0.150) << "axis " << axis;
    EXPECT_GT(st.first_error_m, 1e-3) << "axis " << axis;  // the filter was on
    EXPECT_LT(st.raw_worst_m, spec.tolerance_m) << "axis " << axis;  // the noise leaves room
  }
}

TEST(Mouse6dDynamics, ResolutionAt30cm) {
  const Mouse6dSetup s;
  const Resolution6 r = measure_resolution6(s, default_jitter_cases().front(), 6);
  std::printf("resolution: %.3f %.3f %.3f mm, %.3f %.3f %.3f deg\n", r.step[0] * 1e3,
              r.step[1] * 1e3, r.step[2] * 1e3, r.step[3], r.step[4], r.step[5]);
  for (int a = 0; a < 3; ++a) EXPECT_LE(r.step[a], 0.5e-3) << "axis " << a;
  for (int a = 3; a < 6; ++a) EXPECT_LE(r.step[a], 0.2) << "axis " << a;
}

void print(const RangeZ6& r) {
  for (const auto& p : r.points)
    std::printf("z %.2f m: %d/%d tracked, pos worst %.2f mm, angle worst %.2f deg: %s\n", p.z_m,
                p.check.tracked, p.check.frames, p.check.position_m.worst * 1e3,
                p.check.angle_deg.worst, p.check.holds() ? "holds" : p.check.failure.c_str());
  std::printf("below: %s\nabove: %s\n", r.below_min.c_str(), r.above_max.c_str());
}

TEST(Mouse6dDynamics, RangeInZFrom14cmTo2m) {
  const Mouse6dSetup s;
  // Near: frontal (tilted 20 degrees the 80 x 60 mm pattern leaves the view below 18 cm).
  const RangeZ6 near = measure_range_z6(s, {0, 0, 0}, 0.30, {0.20, 0.14, 0.10}, {}, 4);
  print(near);
  EXPECT_LE(near.min_z_m, 0.14 + 1e-9);  // thesis: 14 cm
  EXPECT_GT(near.min_z_m, 0.10);         // at 10 cm the LEDs leave the view
  EXPECT_NE(near.below_min.find("fewer than four blobs"), std::string::npos) << near.below_min;
  // Far, at the protocol's 20/20/20 degrees: thesis 1.0 m; the goal is 2 m.
  const RangeZ6 far = measure_range_z6(s, {20, 20, 20}, 0.30, {}, {1.0, 2.0, 4.0}, 8);
  print(far);
  EXPECT_GE(far.max_z_m, 2.0 - 1e-9);
  EXPECT_LT(far.max_z_m, 4.0);  // 3 mm LEDs at 4 m are too faint for the 25 DN threshold
  const auto& at2m = far.points[far.points.size() - 2];
  ASSERT_NEAR(at2m.z_m, 2.0, 1e-9);
  EXPECT_LT(at2m.check.position_m.worst, 0.02);  // measured ~5 mm worst, 2.3 mm RMS
  EXPECT_LT(at2m.check.angle_deg.worst, 2.0);    // measured ~0.5 deg
  // What ends it is the LEDs' brightness against the threshold: at 15 DN, 3 m holds.
  device::Mouse6dProcessing low = device::default_mouse6d_processing();
  low.detect.threshold = 15;
  const PoseCheck6 at3m =
      check_pose6(s, pose_deg(20, 20, 20, {0, 0, 3.0}), 4, {}, "", nullptr, low);
  EXPECT_TRUE(at3m.holds()) << describe_failure(at3m);
}

TEST(Mouse6dDynamics, OrientationRange) {
  const Mouse6dSetup s;
  const AngleRange6 rz = measure_angle_range6(s, 2, 0.30, 45.0, 180.0, 2);
  const AngleRange6 rx = measure_angle_range6(s, 0, 0.30, 15.0, 90.0, 2);
  std::printf("RZ %.0f..%.0f; RX %.0f..%.0f (below: %s; above: %s)\n", rz.min_deg, rz.max_deg,
              rx.min_deg, rx.max_deg, rx.below_min.c_str(), rx.above_max.c_str());
  // The in-plane turn is unlimited (L1 tells the corners apart): the full circle.
  EXPECT_EQ(rz.min_deg, -180.0);
  EXPECT_EQ(rz.max_deg, 180.0);
  // Tilting away: at least the thesis's 45 degrees, and it ends (LEDs seen edge-on are too
  // dim) with a stated reason, not a false pose.
  EXPECT_GE(rx.max_deg, 45.0);
  EXPECT_LE(rx.min_deg, -45.0);
  EXPECT_LT(rx.max_deg, 90.0);
  EXPECT_EQ(rx.above_max.find("false pose"), std::string::npos) << rx.above_max;
}

TEST(Mouse6dDynamics, ReportNeedsItsRuns) {
  Mouse6dDynamicsReport empty;
  std::ostringstream out;
  EXPECT_THROW(write_dynamics_markdown(empty, out, "x"), std::invalid_argument);
}

}  // namespace
}  // namespace vg::protocol
