// Table 5.1 with the protocol (docs/protocol.md) on rendered frames, through the tracker's own
// 6-DOF processing, on a reduced grid (the full one is `vg-measure mouse6d`): calibrated mode
// within +-0.2 mm / +-0.2 degrees on the k1 = -0.2 lens and on the ideal lens, its noise at
// the Cramer-Rao bound, no bias without noise, the grid keeps the pattern in view; auto-calibrated
// mode better than the thesis on k1 = -0.2 and within +-2 mm / +-2 degrees on the ideal lens;
// the error-along-X comparison (Figure 5.3); the trigger end to end.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include <gtest/gtest.h>

#include "vg/protocol/mouse6d_protocol.hpp"

namespace vg::protocol {
namespace {

// 3 x 3 positions (the grid's corners, edge centres and centre) at the given depths.
synth::GridSpec reduced_grid(std::vector<double> depths, int frames_per_point) {
  synth::GridSpec g = mouse6d_grid(std::move(depths), 20.0, frames_per_point);
  g.points = 3;
  return g;
}

void print(const char* what, const Accuracy6& a) {
  std::printf(
      "%s: X %.3f Y %.3f Z %.3f mm, RX %.3f RY %.3f RZ %.3f deg worst (RMS Z %.3f mm, RY %.3f "
      "deg); noise Z %.4f mm RY %.4f deg, CRB Z %.4f mm RY %.4f deg; lost %d/%d\n",
      what, a.x.worst * 1e3, a.y.worst * 1e3, a.z.worst * 1e3, a.rx.worst, a.ry.worst, a.rz.worst,
      a.z.rms * 1e3, a.ry.rms, a.noise_std[2] * 1e3, a.noise_std[4], a.crb_rms[2] * 1e3,
      a.crb_rms[4], a.lost, a.frames);
}

void expect_within(const Accuracy6& a, double position_m, double angle_deg) {
  EXPECT_EQ(a.lost, 0);
  EXPECT_LT(a.x.worst, position_m);
  EXPECT_LT(a.y.worst, position_m);
  EXPECT_LT(a.z.worst, position_m);
  EXPECT_LT(a.rx.worst, angle_deg);
  EXPECT_LT(a.ry.worst, angle_deg);
  EXPECT_LT(a.rz.worst, angle_deg);
}

TEST(Mouse6dProtocol, CalibratedWithinTwoTenthsOnBothLenses) {
  // Measured on the full grid (75 positions x 4 frames): Z 0.073 mm, RX 0.045 deg worst on
  // k1 = -0.2; 0.052 mm, 0.035 deg on the ideal lens. The goal leaves ~3x margin.
  for (const Lens lens : {Lens::Distorted, Lens::Ideal}) {
    Mouse6dSetup s;
    s.lens = lens;
    s.centre = CentreMethod::SpotFit;
    const Accuracy6 a = measure_accuracy6(s, reduced_grid({0.25, 0.30, 0.35}, 2));
    print(s.label().c_str(), a);
    EXPECT_EQ(a.frames, 54);
    expect_within(a, 0.2e-3, 0.2);
  }
}

TEST(Mouse6dProtocol, NoiseIsAtTheCramerRaoBoundAndTheSpotFitBeatsTheWindowedCentroid) {
  Mouse6dSetup fit;
  fit.centre = CentreMethod::SpotFit;
  const synth::GridSpec g = reduced_grid({0.30}, 10);
  const Accuracy6 a = measure_accuracy6(fit, g);
  Mouse6dSetup windowed = fit;
  windowed.centre = CentreMethod::Windowed;
  const Accuracy6 w = measure_accuracy6(windowed, g);
  print("spot fit", a);
  print("windowed centroid", w);
  for (const std::size_t axis : {2u, 3u, 4u}) {  // Z, RX, RY: the weak axes
    EXPECT_GT(a.noise_std[axis], 0.7 * a.crb_rms[axis]) << axis;
    EXPECT_LT(a.noise_std[axis], 1.35 * a.crb_rms[axis]) << axis;
    EXPECT_GT(w.noise_std[axis], 1.2 * a.noise_std[axis]) << axis;  // measured ~1.5x
  }
}

TEST(Mouse6dProtocol, NoiseFreeFramesHaveNoMeasurableBias) {
  Mouse6dSetup s;
  s.noise = false;
  s.centre = CentreMethod::SpotFit;
  const Accuracy6 a = measure_accuracy6(s, reduced_grid({0.25, 0.35}, 1));
  print("noise-free", a);
  expect_within(a, 0.01e-3, 0.01);  // measured 0.003 mm, 0.002 deg
}

TEST(Mouse6dProtocol, GridKeepsEveryLedInViewAtEveryDepth) {
  // A grid of a fixed extent (+-30 x +-20 mm also at 25 cm) would cut LEDs at the image
  // border: 13/25 positions on the ideal lens, 5/25 on k1 = -0.2, the cut spots biasing Z ~1 mm.
  for (const Lens lens : {Lens::Distorted, Lens::Ideal}) {
    Mouse6dSetup s;
    s.lens = lens;
    const synth::SyntheticCamera cam(mouse6d_scene(s, synth::grid_motion(mouse6d_grid())));
    double margin = 1e9;
    for (std::int64_t k = 0; k < cam.scene().frame_count(); ++k)
      for (const synth::LedTruth& l : cam.truth(k).leds) {
        if (!l.on) continue;
        const double r = l.diameter_px / 2;
        margin = std::min(
            {margin, l.uv.x + 0.5 - r, 639.5 - l.uv.x - r, l.uv.y + 0.5 - r, 479.5 - l.uv.y - r});
      }
    std::printf("%s: smallest LED margin to the border %.1f px\n", s.label().c_str(), margin);
    EXPECT_GT(margin, 2.0);
  }
}

TEST(Mouse6dProtocol, AutoCalibratedWithinTwoOnTheIdealLensAndBetterThanTheThesisOnK1) {
  Mouse6dSetup s;
  s.mode = PoseMode::Autocal;
  s.lens = Lens::Ideal;
  s.centre = CentreMethod::SpotFit;
  const Accuracy6 ideal = measure_accuracy6(s, reduced_grid({0.25, 0.30, 0.35}, 1));
  print(s.label().c_str(), ideal);
  expect_within(ideal, 2e-3, 2.0);  // measured (full grid) 0.24 mm, 0.10 deg
  EXPECT_LT(std::abs(ideal.focal_error), 0.005);

  s.lens = Lens::Distorted;
  const Accuracy6 k1 = measure_accuracy6(s, reduced_grid({0.25, 0.30, 0.35}, 1));
  print(s.label().c_str(), k1);
  EXPECT_EQ(k1.lost, 0);
  // Thesis Table 5.1: X +-6, Y +-3, Z +-8 mm when centred, RX/RY +-11, RZ +-3 degrees.
  // Measured on the full grid: 0.36, 0.26, 5.9 (centred) mm, 1.9, 2.9, 0.63 degrees.
  EXPECT_LT(k1.x.worst, 6e-3);
  EXPECT_LT(k1.y.worst, 3e-3);
  EXPECT_LT(k1.z_centred.worst, 8e-3);
  EXPECT_LT(k1.rx.worst, 11.0);
  EXPECT_LT(k1.ry.worst, 11.0);
  EXPECT_LT(k1.rz.worst, 3.0);
}

TEST(Mouse6dProtocol, ErrorAlongXCurvesForAutoCalibrationAndStaysFlatCalibrated) {
  const std::vector<double> xs{-0.04, 0.0, 0.04};
  Mouse6dSetup cal;
  cal.centre = CentreMethod::SpotFit;
  Mouse6dSetup autocal = cal;
  autocal.mode = PoseMode::Autocal;
  const ErrorAlongX c = measure_error_along_x(cal, xs, 20.0, 1);
  const ErrorAlongX a = measure_error_along_x(autocal, xs, 20.0, 1);
  for (std::size_t i = 0; i < xs.size(); ++i) {
    std::printf("X %+.0f mm: calibrated X err %+.3f mm, auto-calibrated %+.3f mm\n", xs[i] * 1e3,
                c.mean_error[i][0] * 1e3, a.mean_error[i][0] * 1e3);
    EXPECT_EQ(c.lost[i], 0);
    EXPECT_EQ(a.lost[i], 0);
    EXPECT_LT(std::abs(c.mean_error[i][0]), 0.05e-3);
  }
  // Without a distortion model the auto-calibrated X error grows away from the centre
  // (measured: +0.014, -0.021, +0.370 mm at -40, 0, +40 mm).
  EXPECT_GT(std::max(std::abs(a.mean_error[0][0]), std::abs(a.mean_error[2][0])),
            std::abs(a.mean_error[1][0]) + 0.1e-3);
  std::ostringstream svg;
  write_error_along_x_svg({{"auto", a}, {"calibrated", c}}, svg);
  EXPECT_NE(svg.str().find("<svg"), std::string::npos);
  EXPECT_NE(svg.str().find("<polyline"), std::string::npos);
  EXPECT_EQ(svg.str().find("nan"), std::string::npos);
}

TEST(Mouse6dProtocol, TriggerEdgesAtMostOneFrameLateWithDebouncing) {
  Mouse6dSetup s;
  for (int confirm : {1, 2}) {
    const TriggerTiming t = measure_trigger(s, 360, confirm);
    std::printf("confirm %d: presses %d/%d releases %d/%d worst delay %d spurious %d\n", confirm,
                t.presses, t.true_presses, t.releases, t.true_releases, t.worst_delay_frames,
                t.spurious);
    EXPECT_EQ(t.presses, t.true_presses);
    EXPECT_EQ(t.releases, t.true_releases);
    EXPECT_EQ(t.spurious, 0);
    EXPECT_LE(t.worst_delay_frames, confirm - 1);
  }
}

}  // namespace
}  // namespace vg::protocol
