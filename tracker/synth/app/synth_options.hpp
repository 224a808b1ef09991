#pragma once
// vg-synth's options and how they turn into a scene (kept apart from the command line parsing
// so the rules can be read in one place).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "vg/synth/synthetic_camera.hpp"

namespace vg::synth::app {

struct SynthOptions {
  std::string scene{"mouse6d-static"};
  std::string device;       // mouse6d | mouse4d | laser; empty: the scene's
  std::string motion;       // static | grid | lissajous; empty: the scene's
  std::int64_t frames{-1};  // < 0: the scene's count
  std::uint64_t seed{1};

  // Camera.
  std::optional<double> fov_deg;
  std::optional<std::string> size;    // WxH
  std::vector<double> camera_matrix;  // fx fy cx cy
  std::optional<double> k1, k2, p1, p2, k3;

  // Motion.
  std::vector<double> pose;  // x y z (m) rx ry rz (deg)
  std::vector<double> depths;
  std::vector<double> grid_extent;  // half extent X Y (m)
  std::vector<double> grid_angles;  // rx ry rz (deg)
  int grid_points{5};
  int frames_per_point{1};
  double speed{1.0};
  std::optional<double> peak_speed_mps;  // overrides speed
  int trigger_period{-1}, trigger_on{-1};

  // Device.
  std::string device_file;  // 6-DOF LED geometry (vg::identify device file, YAML or JSON)
  bool mark_b{false};
  std::optional<double> led_radiance, led_radius_mm, emission_exponent;

  // Sensor.
  bool no_noise{false};
  std::optional<double> read_noise, gain, ambient, black_level, exposure, psf;
  std::vector<double> ambient_gradient;    // du dv (DN per px)
  std::vector<std::string> distractors;    // "u,v,diameter,level"
  std::vector<std::string> device_lights;  // "x,y,z" mm in the device frame

  // Camera effects (docs/synth.md "Camera effects").
  std::optional<double> halo_fraction, halo_sigma, halo_grain;
  int hot_pixels{0};
  std::optional<double> hot_pixel_level, hot_pixel_pairs;
  std::optional<double> desk_y, desk_reflectance, desk_blur;
  std::optional<double> analog_gain, rolling_shutter, defocus, vignetting;
  std::optional<double> flicker, mains_hz, flicker_phase, full_well, bloom_rows;

  // Exposure and blur.
  int blur_samples{1};
  std::optional<double> exposure_fraction, fps;

  // Laser screen.
  std::optional<double> screen_contrast;
  std::optional<double> screen_angle_deg, screen_distance_m;  // laser_screen()'s placement
  bool laser_off{false};
};

// Throws std::invalid_argument with a message naming the bad option.
Scene scene_from_options(const SynthOptions& o);

}  // namespace vg::synth::app
