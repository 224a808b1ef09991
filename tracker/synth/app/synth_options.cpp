#include "synth_options.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#ifdef VG_SYNTH_HAS_IDENTIFY
#include "vg/identify/pattern.hpp"
#endif
#include "vg/camera/distortion_check.hpp"

namespace vg::synth::app {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

void need(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}

// The camera.yaml vg-synth writes must be one vg-tracker reads: the same distortion rule
// (vg::camera::distortion_problem, docs/tracker.md "Camera file: distortion bounds").
camera::CameraModel usable_lens(camera::CameraModel c) {
  if (const auto problem = camera::distortion_problem(c))
    throw std::invalid_argument("lens (--k1 --k2 --p1 --p2 --k3 with --fov/--camera-matrix): " +
                                *problem);
  return c;
}

bool all_finite(const std::vector<double>& v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

std::vector<double> parse_numbers(const std::string& text, const std::string& option) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    need(used == item.size() && used > 0 && std::isfinite(v),
         option + ": '" + text + "' is not a comma-separated list of numbers");
    out.push_back(v);
  }
  return out;
}

camera::CameraModel camera_from_options(const SynthOptions& o) {
  int width = 640, height = 480;
  if (o.size) {
    const auto x = o.size->find('x');
    need(x != std::string::npos, "--size: expected WxH, e.g. 640x480, got '" + *o.size + "'");
    try {
      std::size_t used_w = 0, used_h = 0;
      const std::string w = o.size->substr(0, x), h = o.size->substr(x + 1);
      width = std::stoi(w, &used_w);
      height = std::stoi(h, &used_h);
      need(used_w == w.size() && used_h == h.size(), "");
    } catch (const std::exception&) {
      throw std::invalid_argument("--size: expected WxH, e.g. 640x480, got '" + *o.size + "'");
    }
    need(width > 0 && height > 0 && width <= 8192 && height <= 8192,
         "--size: width and height must be 1..8192");
  }
  std::vector<double> distortion;
  if (o.k1 || o.k2 || o.p1 || o.p2 || o.k3) {
    distortion = {o.k1.value_or(0.0), o.k2.value_or(0.0), o.p1.value_or(0.0), o.p2.value_or(0.0)};
    if (o.k3) distortion.push_back(*o.k3);
  }
  if (!o.camera_matrix.empty()) {
    need(!o.fov_deg, "--camera-matrix and --fov are exclusive");
    need(o.camera_matrix.size() == 4, "--camera-matrix: expected fx,fy,cx,cy");
    return usable_lens(camera::CameraModel(
        {o.camera_matrix[0], o.camera_matrix[1], o.camera_matrix[2], o.camera_matrix[3]},
        {width, height}, distortion));
  }
  const double fov = o.fov_deg.value_or(37.0);
  need(fov > 0.0 && fov < 180.0, "--fov: must be in (0, 180) degrees");
  return usable_lens(camera::from_fov(width, height, fov * kDeg, distortion));
}

std::string default_scene_for_device(const std::string& device) {
  if (device == "mouse6d") return "mouse6d-static";
  if (device == "mouse4d") return "mouse4d-static";
  if (device == "laser") return "laser";
  throw std::invalid_argument("--device: expected mouse6d, mouse4d or laser, got '" + device + "'");
}

LedDevice device_from_file(const std::string& path) {
#ifdef VG_SYNTH_HAS_IDENTIFY
  const identify::Pattern pattern = identify::load_pattern(path);
  LedDevice d = mouse6d_device();
  const Led model = d.leds.front();
  d.leds.clear();
  d.trigger_led.clear();
  for (const identify::PatternLed& p : pattern.leds()) {
    Led led = model;
    led.name = p.name;
    led.position_m = {p.position_m.x, p.position_m.y, 0.0};
    d.leds.push_back(led);
    if (p.role == identify::LedRole::Trigger) d.trigger_led = p.name;
  }
  return d;
#else
  throw std::invalid_argument("--device-file " + path + ": built without vg_identify");
#endif
}

// The camera effects' flags (docs/synth.md "Camera effects"; the scene's constructor checks
// ranges, the flags' own checks name them first).
void apply_effects(const SynthOptions& o, Scene& s) {
  if (o.halo_fraction) s.led_halo_fraction = *o.halo_fraction;
  if (o.halo_sigma) s.led_halo_sigma_px = *o.halo_sigma;
  if (o.halo_grain) s.led_halo_grain = *o.halo_grain;
  s.hot_pixels.count = o.hot_pixels;
  if (o.hot_pixel_level) s.hot_pixels.level_dn = *o.hot_pixel_level;
  if (o.hot_pixel_pairs) s.hot_pixels.pair_fraction = *o.hot_pixel_pairs;
  need(o.desk_y || (!o.desk_reflectance && !o.desk_blur),
       "--desk-reflectance and --desk-blur need --desk-y (the desk plane)");
  if (o.desk_y) {
    need(s.device.has_value(), "--desk-y: applies to mouse6d and mouse4d");
    DeskReflection d;
    d.plane_y_m = *o.desk_y;
    if (o.desk_reflectance) d.reflectance = *o.desk_reflectance;
    if (o.desk_blur) d.blur_px = *o.desk_blur;
    s.desk = d;
  }
  if (o.analog_gain) s.sensor.analog_gain = *o.analog_gain;
  if (o.rolling_shutter) s.rolling_shutter_readout = *o.rolling_shutter;
  if (o.defocus) s.defocus_radius_px = *o.defocus;
  if (o.vignetting) s.vignetting_corner = *o.vignetting;
  need(o.flicker || (!o.mains_hz && !o.flicker_phase),
       "--mains-hz and --flicker-phase need --flicker (its depth)");
  if (o.flicker) s.flicker.depth = *o.flicker;
  if (o.mains_hz) s.flicker.mains_hz = *o.mains_hz;
  if (o.flicker_phase) s.flicker.phase_deg = *o.flicker_phase;
  need(o.full_well || !o.bloom_rows, "--bloom-rows needs --full-well");
  if (o.full_well) s.blooming.full_well_dn = *o.full_well;
  if (o.bloom_rows) s.blooming.along_rows = *o.bloom_rows;
  for (const std::string& text : o.device_lights) {
    need(s.device.has_value(), "--device-light: applies to mouse6d and mouse4d");
    const auto v = parse_numbers(text, "--device-light");
    need(v.size() == 3, "--device-light: expected x,y,z (mm, device frame), got '" + text + "'");
    need(std::abs(v[0]) <= 10000 && std::abs(v[1]) <= 10000 && std::abs(v[2]) <= 10000,
         "--device-light: '" + text + "' is more than 10 m from the device");
    Led light = s.device->leds.front();
    light.name = "light" + std::to_string(s.device_lights.size() + 1);
    light.position_m = {v[0] * 1e-3, v[1] * 1e-3, v[2] * 1e-3};
    light.marked = false;
    light.on = true;
    s.device_lights.push_back(light);
  }
}

std::string scene_device(const std::string& scene) { return scene.substr(0, scene.find('-')); }

}  // namespace

Scene scene_from_options(const SynthOptions& o) {
  std::string name = o.scene;
  if (!o.device.empty()) {
    const std::string fallback = default_scene_for_device(o.device);
    if (scene_device(name) != o.device) name = fallback;
  }
  const camera::CameraModel camera = camera_from_options(o);
  Scene s = make_scene(name, camera);
  s.seed = o.seed;

  if (!o.device_file.empty()) {
    need(s.device && s.device->name == "mouse6d", "--device-file: applies to the 6-DOF device");
    s.device = device_from_file(o.device_file);
  }
  if (s.device) {
    const bool four = s.device->name == "mouse4d";
    if (four && o.mark_b) s.device = mouse4d_device(true);
    for (Led& led : s.device->leds) {
      if (o.led_radiance) led.radiance_dn = *o.led_radiance;
      if (o.led_radius_mm) led.radius_m = *o.led_radius_mm * 1e-3;
    }
    if (o.emission_exponent) s.device->emission_exponent = *o.emission_exponent;

    const Pose start = s.motion.at(0.0).pose;
    Pose pose = start;
    if (!o.pose.empty()) {
      need(o.pose.size() == 6, "--pose: expected x,y,z,rx,ry,rz (m, deg)");
      need(all_finite(o.pose), "--pose: values must be finite numbers");
      pose =
          Pose::from_euler_deg(o.pose[3], o.pose[4], o.pose[5], {o.pose[0], o.pose[1], o.pose[2]});
    }
    const std::string motion = o.motion.empty() ? (o.pose.empty() ? "" : "static") : o.motion;
    if (motion == "static") {
      s.motion = static_motion(pose, 300);
    } else if (motion == "grid") {
      GridSpec g;
      g.points = o.grid_points;
      g.frames_per_point = o.frames_per_point;
      if (four) {
        g.half_extent_x_m = 0.08, g.half_extent_y_m = 0.06, g.depths_m = {0.5, 1.0, 1.5};
      } else {
        g.half_extent_x_m = 0.04, g.half_extent_y_m = 0.03, g.depths_m = {0.3, 0.4, 0.5};
        g.rx_deg = 15.0, g.ry_deg = 15.0;
      }
      if (!o.depths.empty()) g.depths_m = o.depths;
      for (double z : g.depths_m)
        need(std::isfinite(z) && z > 0, "--depths: must be positive distances in front (m)");
      if (!o.grid_extent.empty()) {
        need(o.grid_extent.size() == 2, "--grid-extent: expected X,Y half extents (m)");
        need(all_finite(o.grid_extent), "--grid-extent: values must be finite numbers");
        g.half_extent_x_m = o.grid_extent[0], g.half_extent_y_m = o.grid_extent[1];
      }
      if (!o.grid_angles.empty()) {
        need(o.grid_angles.size() == 3, "--grid-angles: expected rx,ry,rz (deg)");
        need(all_finite(o.grid_angles), "--grid-angles: values must be finite numbers");
        g.rx_deg = o.grid_angles[0], g.ry_deg = o.grid_angles[1], g.rz_deg = o.grid_angles[2];
      }
      s.motion = grid_motion(g);
    } else if (motion == "lissajous") {
      LissajousSpec l;
      l.centre =
          o.pose.empty() ? Pose::from_euler_deg(0, 0, 0, {0.0, 0.0, four ? 1.0 : 0.35}) : pose;
      if (four) l.amplitude_m = {0.15, 0.1, 0.3};
      need(o.speed > 0.0 && std::isfinite(o.speed), "--speed: must be > 0");
      l.period_frames = 600.0 / o.speed;
      if (four) l.angle_amplitude_deg = {0.0, 0.0, 30.0};
      if (o.peak_speed_mps) {
        need(*o.peak_speed_mps > 0.0, "--peak-speed: must be > 0");
        const double fps = o.fps.value_or(60.0);
        l.period_frames *= lissajous_peak_speed(l, fps) / *o.peak_speed_mps;
      }
      if (o.trigger_period >= 0) l.trigger_period = o.trigger_period;
      if (o.trigger_on >= 0) l.trigger_on = o.trigger_on;
      s.motion = lissajous_motion(l, 600);
    } else {
      need(motion.empty(), "--motion: expected static, grid or lissajous, got '" + motion + "'");
    }
  } else {
    need(o.motion.empty() && o.pose.empty(), "--motion and --pose apply to mouse4d and mouse6d");
  }

  need(s.screen || (!o.screen_angle_deg && !o.screen_distance_m),
       "--screen-angle and --screen-distance apply to the laser scenes");
  if (s.screen && (o.screen_angle_deg || o.screen_distance_m)) {
    const double angle = o.screen_angle_deg.value_or(15.0);
    const double distance = o.screen_distance_m.value_or(2.0);
    need(std::isfinite(angle) && std::abs(angle) < 80.0,
         "--screen-angle: must be within +-80 degrees");
    need(std::isfinite(distance) && distance >= 0.5 && distance <= 100.0,
         "--screen-distance: must be 0.5..100 m");
    const ProjectedScreen placed = laser_screen(camera, angle, distance);
    s.screen->corners_px = placed.corners_px;
    s.screen->lens = placed.lens;
  }
  if (s.screen) {
    if (o.screen_contrast) s.screen->content_contrast = *o.screen_contrast;
    if (o.laser_off) s.laser_path = nullptr;
  }

  SensorModel& sn = s.sensor;
  if (o.no_noise) sn.noise = false;
  if (o.read_noise) sn.read_noise_dn = *o.read_noise;
  if (o.gain) sn.electrons_per_dn = *o.gain;
  if (o.ambient) sn.ambient_dn = *o.ambient;
  if (o.black_level) sn.black_level_dn = *o.black_level;
  if (o.exposure) sn.exposure_scale = *o.exposure;
  if (o.psf) sn.psf_sigma_px = *o.psf;
  if (!o.ambient_gradient.empty()) {
    need(o.ambient_gradient.size() == 2, "--ambient-gradient: expected du,dv (DN per px)");
    sn.ambient_gradient_u = o.ambient_gradient[0];
    sn.ambient_gradient_v = o.ambient_gradient[1];
  }
  for (const std::string& d : o.distractors) {
    const auto v = parse_numbers(d, "--distractor");
    need(v.size() == 4, "--distractor: expected u,v,diameter_px,level_dn, got '" + d + "'");
    s.distractors.push_back(Spot{v[0], v[1], v[2], v[3], 0.02, 0.0});
  }
  apply_effects(o, s);
  s.motion_blur_samples = o.blur_samples;
  if (o.exposure_fraction) s.exposure_fraction = *o.exposure_fraction;
  if (o.fps) {
    need(std::isfinite(*o.fps) && *o.fps <= 10000, "--fps: must be at most 10000");
    s.fps = *o.fps;
  }
  if (o.frames >= 0) {
    const Motion m = s.motion;
    s.motion = Motion(m.name(), o.frames, [m](double t) { return m.at(t); });
  }
  return s;
}

}  // namespace vg::synth::app
