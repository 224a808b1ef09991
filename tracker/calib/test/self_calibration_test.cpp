// Self-calibration from the 6-DOF mouse itself (docs/tracker.md, "Self-calibration"): frames of
// the synthetic camera with a k1 = -0.2 lens, the pattern moving about 35 cm away
// (mouse6d-lissajous, 600 frames at 60 Hz: 10 s), then the 6-DOF mouse on the 75 rendered
// frames of the protocol grid with the camera file it gives, against the ground truth.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "vg/calib/pattern_views.hpp"
#include "vg/device/mouse6d_processor.hpp"
#include "vg/pose6/rotation.hpp"
#include "vg/synth/synthetic_camera.hpp"

namespace vg::calib {
namespace {

camera::CameraModel truth_lens() {
  return camera::from_fov(640, 480, 37.0 * std::numbers::pi / 180.0, {-0.2, 0.0, 0.0, 0.0});
}

Frame frame_of(const synth::SyntheticFrame& s) {
  return Frame{s.image, s.truth.frame, s.truth.stamp_ns, "synthetic"};
}

PatternCalibration self_calibrate(const camera::CameraModel& lens) {
  const synth::SyntheticCamera camera(synth::make_scene("mouse6d-lissajous", lens));
  PatternViewCollector collector(identify::default_pattern(), 45.0);  // a rough guess
  for (std::int64_t i = 0; i < camera.scene().frame_count(); ++i)
    collector.add(frame_of(camera.render(i)));
  std::printf("%zu views of %lld frames, %d of 48 cells covered\n%s", collector.views().size(),
              static_cast<long long>(collector.frames_seen()), collector.coverage().cells_covered(),
              collector.coverage().picture().c_str());
  CalibrationOptions options;
  options.zero_tangential = true;
  return calibrate_from_views(collector.select(80), collector.image_size(), options, 12);
}

struct Errors {
  double position_mm{0}, angle_deg{0};
  int tracked{0}, frames{0};
};

// The 6-DOF mouse with `camera` on the protocol grid seen through `lens`: worst errors.
Errors grid_errors(const camera::CameraModel& lens, const camera::CameraModel& camera) {
  const synth::SyntheticCamera synth(synth::make_scene("mouse6d-grid", lens));
  device::Mouse6dProcessor mouse(device::CameraSource::from_model(camera),
                                 device::default_mouse6d_processing());
  Errors e;
  for (std::int64_t i = 0; i < synth.scene().frame_count(); ++i) {
    const synth::SyntheticFrame f = synth.render(i);
    const device::Mouse6dResult r = mouse.process(frame_of(f));
    ++e.frames;
    if (!r.pose || !f.truth.pose) continue;
    ++e.tracked;
    e.position_mm = std::max(e.position_mm, (r.pose->position_m - f.truth.pose->t).norm() * 1e3);
    e.angle_deg =
        std::max(e.angle_deg, pose6::rotation_angle_between(r.pose->rotation, f.truth.pose->R) *
                                  180.0 / std::numbers::pi);
  }
  return e;
}

TEST(SelfCalibration, RecoversTheLensFromTenSecondsOfThePatternMoving) {
  const camera::CameraModel lens = truth_lens();
  const PatternCalibration c = self_calibrate(lens);
  const camera::CameraModel& m = c.result.model;
  std::printf(
      "fx %.3f (true %.3f) fy %.3f cx %.3f (%.1f) cy %.3f (%.1f) k1 %.5f k2 %.5f, "
      "RMS %.3f px, %zu views (%zu dropped)\n",
      m.fx(), lens.fx(), m.fy(), m.cx(), lens.cx(), m.cy(), lens.cy(), m.distortion()[0],
      m.distortion()[1], c.result.rms_px, c.views_used, c.views_dropped);
  EXPECT_NEAR(m.fx() / lens.fx(), 1.0, 0.005);
  EXPECT_NEAR(m.fy() / lens.fy(), 1.0, 0.005);
  EXPECT_NEAR(m.cx(), lens.cx(), 2.0);
  EXPECT_NEAR(m.cy(), lens.cy(), 2.0);
  EXPECT_NEAR(m.distortion()[0], -0.2, 0.01);

  const Errors with_estimate = grid_errors(lens, m);
  const Errors with_truth = grid_errors(lens, lens);
  std::printf(
      "6-DOF on the grid, worst error: self-calibrated %.3f mm %.3f deg (%d/%d tracked), "
      "true lens %.3f mm %.3f deg (%d/%d)\n",
      with_estimate.position_mm, with_estimate.angle_deg, with_estimate.tracked,
      with_estimate.frames, with_truth.position_mm, with_truth.angle_deg, with_truth.tracked,
      with_truth.frames);
  EXPECT_EQ(with_estimate.tracked, with_estimate.frames);
  EXPECT_LE(with_estimate.position_mm, 0.5);
  EXPECT_LE(with_estimate.angle_deg, 0.2);
}

TEST(SelfCalibration, TooFewViewsIsAClearError) {
  PatternViewCollector collector(identify::default_pattern(), 45.0);
  const synth::SyntheticCamera camera(synth::make_scene("mouse6d-static", truth_lens()));
  for (std::int64_t i = 0; i < 5; ++i) collector.add(frame_of(camera.render(i)));
  EXPECT_EQ(collector.views().size(), 5u);
  EXPECT_THROW(
      {
        try {
          calibrate_from_views(collector.views(), collector.image_size(), {}, 12);
        } catch (const CalibrationError& e) {
          EXPECT_NE(std::string(e.what()).find("at least 12 views"), std::string::npos) << e.what();
          throw;
        }
      },
      CalibrationError);
}

TEST(SelfCalibration, AFrameOfAnotherSizeIsRefused) {
  PatternViewCollector collector(identify::default_pattern(), 45.0);
  collector.add(Frame{cv::Mat(480, 640, CV_8UC1, cv::Scalar(0)), 0, 0, "a"});
  EXPECT_THROW(collector.add(Frame{cv::Mat(240, 320, CV_8UC1, cv::Scalar(0)), 1, 0, "b"}),
               std::invalid_argument);
}

}  // namespace
}  // namespace vg::calib
