#include <cmath>
#include <numbers>
#include <optional>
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

cv::Point2d lerp(const cv::Point2d& a, const cv::Point2d& b, double f) { return a + (b - a) * f; }

// The presentation's click script (scenes/presentation-screen.json's buttons "play" at screen
// px (416, 640) and "next" at (800, 640)): a dwell on play, a blink on next. Frame k of the
// scene; a trembling hand holds +-2 px.
std::optional<cv::Point2d> click_script(std::int64_t k) {
  const auto t = static_cast<double>(k);
  const cv::Point2d play(416, 640), next(800, 640), away(600, 250);
  const cv::Point2d tremble(2.0 * std::sin(1.7 * t), 2.0 * std::cos(2.3 * t));
  if (k < 25) return lerp({150, 300}, play, (t - 10.0) / 15.0);
  if (k < 90) return play + tremble;  // 65 frames: a dwell (1 s) at 60 fps or 30
  if (k < 110) return lerp(play, next, (t - 90.0) / 20.0);
  if (k < 130) return next + tremble;  // too short for a dwell at 30 fps or 60
  if (k < 139) return std::nullopt;    // off 9 frames (a gap of 0.17 s at 60 fps, 0.33 at 30)
  if (k < 149) return next + tremble;  // back: a blink
  if (k < 169) return lerp(next, away, (t - 149.0) / 20.0);
  return away + cv::Point2d(150.0 * std::sin(0.05 * (t - 169.0)), 0.0);  // wandering
}

}  // namespace

ProjectedScreen laser_screen(const camera::CameraModel& camera, double off_axis_deg,
                             double distance_m) {
  const Pose pose = Pose::from_euler_deg(0.0, off_axis_deg, 0.0, {0.0, 0.0, distance_m});
  ProjectedScreen s = screen_from_rectangle(camera, pose, 1.0, 0.75);
  s.laser_screen_px = cv::Point2d(512.0, 384.0);
  return s;
}

std::vector<std::string> scene_names() {
  return {"mouse6d-static", "mouse6d-grid", "mouse6d-lissajous", "mouse4d-static",
          "mouse4d-grid",   "laser",        "laser-calibration", "laser-clicks"};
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
  } else if (name == "laser-clicks") {
    s.screen = laser_screen(s.camera);
    s.screen_white_frames = 10;
    s.motion = static_motion(Pose{}, 240);
    s.laser_path = click_script;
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
