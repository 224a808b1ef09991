#pragma once
// Scenes and helpers shared by the 6-DOF device tests (mouse6d_processor_test.cpp,
// mouse6d_roi_test.cpp) and the 6-DOF rate benchmark (bench/pose6/rate_bench.cpp): the camera
// as a calibration would give it, frames with their stamps, and the hand-held device.
#include <cstdint>
#include <numbers>
#include <vector>

#include "vg/camera/camera_model.hpp"
#include "vg/core/frame.hpp"
#include "vg/synth/synthetic_camera.hpp"

namespace vg::device::test_scenes {

// The scene's true camera, as a perfect calibration file would give it.
inline camera::CameraModel true_camera(const synth::Scene& s) { return s.camera; }

// Frame k of a synthetic camera, with its capture stamp.
inline Frame frame_of(const synth::SyntheticCamera& camera, std::int64_t k) {
  synth::SyntheticFrame f = camera.render(k);
  return Frame{f.image, k, f.truth.stamp_ns, "synthetic"};
}

// The thesis camera (640x480, 37 deg) with a k1 = -0.2 lens and read noise 2 DN, the default
// 6-DOF device, no motion yet.
inline synth::Scene thesis_camera_scene() {
  synth::Scene s;
  s.camera = camera::from_fov(640, 480, 37.0 * std::numbers::pi / 180.0, {-0.2, 0, 0, 0, 0});
  s.sensor.read_noise_dn = 2.0;
  s.device = synth::mouse6d_device();
  return s;
}

// A hand-held device around 35 cm, tilted, turning, periodic over `period_frames` frames (so a
// clip of that many frames loops without a jump); the button pressed 20 of every 60 frames.
inline synth::LissajousSpec hand_held_motion(int period_frames, double amplitude_x_m) {
  synth::LissajousSpec l;
  l.centre = synth::Pose::from_euler_deg(15.0, -10.0, 0.0, {0.0, 0.0, 0.35});
  l.amplitude_m = {amplitude_x_m, 0.03, 0.05};
  l.angle_amplitude_deg = {15.0, 15.0, 30.0};
  l.period_frames = period_frames;
  l.trigger_period = 60;
  l.trigger_on = 20;
  return l;
}

}  // namespace vg::device::test_scenes
