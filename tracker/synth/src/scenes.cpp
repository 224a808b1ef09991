#include <cmath>
#include <numbers>
#include <stdexcept>

#include "vg/synth/synthetic_camera.hpp"

namespace vg::synth {

namespace {

Scene base_scene(const std::string& name, const camera::CameraModel& camera) {
  Scene s;
  s.name = name;
  s.camera = camera;
  return s;
}

// The 6-DOF accuracy grid: the pattern at a fixed set angle (a frontal plane would leave the
// focal length unobservable from the homography, thesis 5.1), 25 positions per depth.
GridSpec mouse6d_grid() {
  GridSpec g;
  g.half_extent_x_m = 0.04;
  g.half_extent_y_m = 0.03;
  g.depths_m = {0.3, 0.4, 0.5};
  g.rx_deg = 15.0;
  g.ry_deg = 15.0;
  return g;
}

GridSpec mouse4d_grid() {
  GridSpec g;
  g.half_extent_x_m = 0.08;
  g.half_extent_y_m = 0.06;
  g.depths_m = {0.5, 1.0, 1.5};
  g.rz_deg = 10.0;
  return g;
}

// A 1.0 x 0.75 m screen 2 m away, turned 15 degrees about the vertical (camera and projector
// optical axes 15 degrees apart, docs/design.md 7).
ProjectedScreen laser_screen(const camera::CameraModel& camera) {
  const Pose pose = Pose::from_euler_deg(0.0, 15.0, 0.0, {0.0, 0.0, 2.0});
  ProjectedScreen s = screen_from_rectangle(camera, pose, 1.0, 0.75);
  s.laser_screen_px = cv::Point2d(512.0, 384.0);
  return s;
}

}  // namespace

std::vector<std::string> scene_names() {
  return {"mouse6d-static", "mouse6d-grid", "mouse6d-lissajous", "mouse4d-static",
          "mouse4d-grid",   "laser",        "laser-calibration"};
}

Scene make_scene(const std::string& name) {
  return make_scene(name, camera::from_fov(640, 480, 37.0 * std::numbers::pi / 180.0));
}

Scene make_scene(const std::string& name, const camera::CameraModel& camera) {
  Scene s = base_scene(name, camera);
  if (name == "mouse6d-static") {
    s.device = mouse6d_device();
    s.motion = static_motion(Pose::from_euler_deg(10.0, -15.0, 5.0, {0.01, -0.005, 0.3}), 300);
  } else if (name == "mouse6d-grid") {
    s.device = mouse6d_device();
    s.motion = grid_motion(mouse6d_grid());
  } else if (name == "mouse6d-lissajous") {
    s.device = mouse6d_device();
    LissajousSpec l;
    l.centre = Pose::from_euler_deg(0.0, 0.0, 0.0, {0.0, 0.0, 0.35});
    l.amplitude_m = {0.04, 0.03, 0.08};
    l.angle_amplitude_deg = {20.0, 20.0, 30.0};
    l.trigger_period = 120;
    l.trigger_on = 30;
    s.motion = lissajous_motion(l, 600);
  } else if (name == "mouse4d-static") {
    s.device = mouse4d_device();
    s.motion = static_motion(Pose::from_euler_deg(0.0, 0.0, 10.0, {0.02, 0.01, 1.0}), 300);
  } else if (name == "mouse4d-grid") {
    s.device = mouse4d_device();
    s.motion = grid_motion(mouse4d_grid());
  } else if (name == "laser" || name == "laser-calibration") {
    s.screen = laser_screen(s.camera);
    s.screen_white_frames = 10;
    const bool calibration_only = name == "laser-calibration";
    s.motion = static_motion(Pose{}, calibration_only ? 10 : 310);
    // The laser sweeps a Lissajous figure over the inner 80 % of the screen.
    const double w = s.screen->screen_width, h = s.screen->screen_height;
    s.laser_path = [w, h](std::int64_t frame) -> std::optional<cv::Point2d> {
      const double phase = 2.0 * std::numbers::pi * static_cast<double>(frame) / 300.0;
      return cv::Point2d(w * (0.5 + 0.4 * std::sin(3.0 * phase + 0.5)),
                         h * (0.5 + 0.4 * std::sin(2.0 * phase)));
    };
  } else {
    std::string known;
    for (const auto& n : scene_names()) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown synthetic scene '" + name + "' (known: " + known + ")");
  }
  return s;
}

}  // namespace vg::synth
