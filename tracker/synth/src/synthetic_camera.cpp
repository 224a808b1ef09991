#include "vg/synth/synthetic_camera.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include <opencv2/core.hpp>

#include "image_effects.hpp"
#include "random.hpp"
#include "screen_painter.hpp"
#include "sensor_noise.hpp"
#include "signal_image.hpp"

namespace vg::synth {

namespace {

void fail(const std::string& what) { throw std::invalid_argument("synthetic scene: " + what); }

bool finite_non_negative(double x) { return std::isfinite(x) && x >= 0.0; }

void validate_device(const LedDevice& d) {
  if (!finite_non_negative(d.emission_exponent)) fail("emission exponent must be >= 0");
  if (!(d.marked_radiance_scale > 0.0) || !(d.marked_radius_scale > 0.0) ||
      !std::isfinite(d.marked_radiance_scale) || !std::isfinite(d.marked_radius_scale))
    fail("marked LED scales must be > 0");
  for (const Led& l : d.leds) {
    if (!l.position_m.allFinite()) fail("LED " + l.name + " has a non-finite position");
    if (!l.normal.allFinite() || l.normal.norm() < 1e-9)
      fail("LED " + l.name + " needs a non-zero normal");
    if (!(l.radius_m > 0.0) || !std::isfinite(l.radius_m))
      fail("LED " + l.name + " radius must be > 0");
    if (!finite_non_negative(l.radiance_dn)) fail("LED " + l.name + " radiance must be >= 0");
  }
  if (!d.trigger_led.empty() && d.find(d.trigger_led) == nullptr)
    fail("trigger LED '" + d.trigger_led + "' is not on the device");
}

void validate_screen(const ProjectedScreen& s) {
  if (s.screen_width <= 0 || s.screen_height <= 0) fail("screen size must be > 0");
  for (const auto& c : s.corners_px)
    if (!std::isfinite(c.x) || !std::isfinite(c.y)) fail("screen corners must be finite");
  double sign = 0.0;
  for (std::size_t i = 0; i < 4; ++i) {
    const auto& a = s.corners_px[i];
    const auto& b = s.corners_px[(i + 1) % 4];
    const auto& c = s.corners_px[(i + 2) % 4];
    const double cross = (b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x);
    if (std::abs(cross) < 1e-9 || (sign != 0.0 && cross * sign < 0.0))
      fail("screen corners must form a convex quadrilateral (TL, TR, BR, BL)");
    sign = cross;
  }
  if (!finite_non_negative(s.level_dn) || !finite_non_negative(s.laser_peak_dn) ||
      !finite_non_negative(s.laser_diameter_px) || !std::isfinite(s.content_contrast))
    fail("screen levels, contrast and laser size must be finite and >= 0");
}

struct LedImage {
  LedTruth truth;
  Spot spot;
};

// The image of a light at p (camera frame) emitting along n (camera frame): its truth and spot.
LedImage image_light(const Scene& scene, const LedDevice& device, const Eigen::Vector3d& p,
                     const Eigen::Vector3d& n, double radius, double radiance) {
  LedImage out;
  LedTruth& t = out.truth;
  t.depth_m = p.z();
  const auto uv = scene.camera.project_in_front(p);
  t.in_front = uv.has_value();
  const double distance = p.norm();
  const double cos_emit = distance > 0.0 ? -n.dot(p) / distance : 0.0;
  t.facing = cos_emit > 0.0;
  if (!t.in_front) return out;
  t.uv = *uv;
  t.in_frame = scene.camera.in_frame(t.uv);
  const double focal = std::sqrt(scene.camera.fx() * scene.camera.fy());
  const double r_px = focal * radius / p.z();
  t.diameter_px = 2.0 * r_px;
  if (!t.facing) return out;
  // Flux = level x image area, with the level from the emission cone and (z/d)^2, so that the
  // flux falls exactly with the inverse square of the distance d (level is radiance-like).
  const double zd = p.z() / distance;
  const double level = radiance * std::pow(cos_emit, device.emission_exponent) * zd * zd;
  out.spot = Spot{t.uv.x,
                  t.uv.y,
                  t.diameter_px,
                  level,
                  scene.led_halo_fraction,
                  scene.led_halo_sigma_px,
                  scene.led_halo_grain,
                  0};
  t.flux_dn = level * 3.14159265358979323846 * r_px * r_px * (1.0 + scene.led_halo_fraction) *
              scene.sensor.exposure_scale;
  return out;
}

double led_radius(const LedDevice& device, const Led& led) {
  return led.radius_m * (led.marked ? device.marked_radius_scale : 1.0);
}

double led_radiance(const LedDevice& device, const Led& led) {
  return led.radiance_dn * (led.marked ? device.marked_radiance_scale : 1.0);
}

LedImage image_led(const Scene& scene, const LedDevice& device, const Led& led,
                   const MotionSample& m) {
  const Eigen::Vector3d p = m.pose.apply(led.position_m);
  const Eigen::Vector3d n = m.pose.R * led.normal.normalized();
  LedImage out =
      image_light(scene, device, p, n, led_radius(device, led), led_radiance(device, led));
  LedTruth& t = out.truth;
  t.name = led.name;
  t.on = led.on && (device.trigger_led.empty() || led.name != device.trigger_led || m.trigger);
  t.visible = t.on && t.facing && t.in_frame;
  return out;
}

// The LED's reflection on the desk: the image of its mirror image through the desk plane,
// dimmed by the reflectance; nullopt when there is none to draw.
std::optional<Spot> desk_reflection(const Scene& scene, const LedDevice& device, const Led& led,
                                    const MotionSample& m) {
  const DeskReflection& desk = *scene.desk;
  Eigen::Vector3d p = m.pose.apply(led.position_m);
  if (!(p.y() < desk.plane_y_m)) return std::nullopt;  // not above the desk
  Eigen::Vector3d n = m.pose.R * led.normal.normalized();
  p.y() = 2.0 * desk.plane_y_m - p.y();
  n.y() = -n.y();
  LedImage mirrored = image_light(scene, device, p, n, led_radius(device, led),
                                  led_radiance(device, led) * desk.reflectance);
  if (!mirrored.truth.in_front || !mirrored.truth.facing) return std::nullopt;
  mirrored.spot.halo_fraction = 0.0;
  return mirrored.spot;
}

void validate_effects(const Scene& s) {
  const HotPixels& h = s.hot_pixels;
  if (h.count < 0 || h.count > 100000) fail("hot pixel count must be in 0..100000");
  if (!(finite_non_negative(h.level_dn) && h.level_dn <= 1000.0))
    fail("hot pixel level must be in [0, 1000] DN");
  if (!(finite_non_negative(h.pair_fraction) && h.pair_fraction <= 1.0))
    fail("hot pixel pair fraction must be in [0, 1]");
  if (!(finite_non_negative(s.led_halo_fraction) && s.led_halo_fraction <= 1.0))
    fail("LED halo fraction must be in [0, 1]");
  if (!(finite_non_negative(s.led_halo_sigma_px) && s.led_halo_sigma_px <= 200.0))
    fail("LED halo sigma must be in [0, 200] px (0: 1.5 x the LED radius + 1)");
  if (!(finite_non_negative(s.led_halo_grain) && s.led_halo_grain <= 4.0))
    fail("LED halo grain must be in [0, 4]");
  if (s.desk) {
    const DeskReflection& d = *s.desk;
    if (!(std::isfinite(d.plane_y_m) && d.plane_y_m > 0.0 && d.plane_y_m <= 100.0))
      fail("desk plane must lie 0..100 m below the camera's axis (plane_y_m in (0, 100])");
    if (!(finite_non_negative(d.reflectance) && d.reflectance <= 1.0))
      fail("desk reflectance must be in [0, 1]");
    if (!(finite_non_negative(d.blur_px) && d.blur_px <= 50.0))
      fail("desk reflection blur must be in [0, 50] px");
  }
  if (!(finite_non_negative(s.rolling_shutter_readout) && s.rolling_shutter_readout <= 1.0))
    fail("rolling shutter readout must be in [0, 1] frame periods");
  if (!(finite_non_negative(s.defocus_radius_px) && s.defocus_radius_px <= 50.0))
    fail("defocus radius must be in [0, 50] px");
  if (!(std::isfinite(s.vignetting_corner) && s.vignetting_corner >= 0.05 &&
        s.vignetting_corner <= 1.0))
    fail("vignetting corner illumination must be in [0.05, 1]");
  if (!(std::isfinite(s.flicker.mains_hz) && s.flicker.mains_hz >= 1.0 &&
        s.flicker.mains_hz <= 1000.0))
    fail("mains frequency must be in [1, 1000] Hz");
  if (!(finite_non_negative(s.flicker.depth) && s.flicker.depth <= 1.0))
    fail("flicker depth must be in [0, 1]");
  if (!std::isfinite(s.flicker.phase_deg)) fail("flicker phase must be finite");
  const Blooming& b = s.blooming;
  if (!(b.full_well_dn == 0.0 || (b.full_well_dn >= 50.0 && b.full_well_dn <= 8192.0)))
    fail("blooming full well must be 0 (off) or in [50, 8192] DN");
  if (!(finite_non_negative(b.along_rows) && b.along_rows <= 1.0))
    fail("blooming share along rows must be in [0, 1]");
  for (const Led& l : s.device_lights) {
    if (!s.device) fail("device lights need a device");
    if (!l.position_m.allFinite() || !l.normal.allFinite() || l.normal.norm() < 1e-9 ||
        !(l.radius_m > 0.0) || !std::isfinite(l.radius_m) || !finite_non_negative(l.radiance_dn))
      fail(
          "device light needs a finite position, a non-zero normal, a radius > 0 and a "
          "radiance >= 0");
  }
}

// The sensor's hot pixels: positions and excess levels drawn from the scene's seed alone.
std::vector<SyntheticCamera::HotPixel> place_hot_pixels(const Scene& s) {
  std::vector<SyntheticCamera::HotPixel> out;
  detail::Random rng(detail::derive_seed(s.seed, 0x486F7450ULL));  // its own stream
  const int w = s.camera.width(), h = s.camera.height();
  for (int k = 0; k < s.hot_pixels.count; ++k) {
    const int x = std::min(w - 1, static_cast<int>(rng.uniform() * w));
    const int y = std::min(h - 1, static_cast<int>(rng.uniform() * h));
    const auto level = static_cast<float>(s.hot_pixels.level_dn * (0.5 + 0.5 * rng.uniform()));
    out.push_back({x, y, level});
    if (rng.uniform() < s.hot_pixels.pair_fraction && x + 1 < w)
      out.push_back({x + 1, y, static_cast<float>(level * (0.5 + 0.5 * rng.uniform()))});
  }
  std::sort(out.begin(), out.end(),
            [](const auto& a, const auto& b) { return a.y != b.y ? a.y < b.y : a.x < b.x; });
  return out;
}

std::optional<cv::Point2d> laser_at(const Scene& scene, std::int64_t frame) {
  if (!scene.screen || !scene.laser_path || frame < scene.screen_white_frames) return std::nullopt;
  return scene.laser_path(frame);
}

}  // namespace

SyntheticCamera::SyntheticCamera(Scene scene) : scene_(std::move(scene)) {
  // The camera is valid by construction; the renderer's limit on its size (signal_image.cpp).
  if (scene_.camera.width() > 16384 || scene_.camera.height() > 16384)
    fail("image size must be 1..16384 px per side, got " + std::to_string(scene_.camera.width()) +
         "x" + std::to_string(scene_.camera.height()));
  detail::validate(scene_.sensor);
  if (scene_.device) validate_device(*scene_.device);
  if (scene_.screen) validate_screen(*scene_.screen);
  if (!(scene_.fps > 0.0) || !std::isfinite(scene_.fps)) fail("fps must be > 0");
  if (!(scene_.exposure_fraction >= 0.0 && scene_.exposure_fraction <= 1.0))
    fail("exposure fraction must be in [0, 1]");
  if (scene_.motion_blur_samples < 1 || scene_.motion_blur_samples > 64)
    fail("motion blur samples must be in 1..64");
  validate_effects(scene_);
  for (const Spot& d : scene_.distractors)
    if (!std::isfinite(d.u) || !std::isfinite(d.v) || !finite_non_negative(d.diameter_px) ||
        !finite_non_negative(d.peak_dn))
      fail("distractor lights need a finite centre and non-negative size and level");
  hot_ = place_hot_pixels(scene_);
  vignetting_ = detail::vignetting_map(scene_.camera, scene_.vignetting_corner);
}

FrameTruth SyntheticCamera::truth(std::int64_t frame) const {
  return truth(frame, static_cast<double>(frame));
}

FrameTruth SyntheticCamera::truth(std::int64_t frame, double time) const {
  FrameTruth t;
  t.frame = frame;
  t.stamp_ns =
      scene_.start_stamp_ns +
      static_cast<std::int64_t>(std::llround(static_cast<double>(frame) * 1e9 / scene_.fps));
  if (scene_.device) {
    const MotionSample m = scene_.motion.at(time);
    t.device = scene_.device->name;
    t.pose = m.pose;
    t.trigger = m.trigger;
    for (const Led& led : scene_.device->leds)
      t.leds.push_back(image_led(scene_, *scene_.device, led, m).truth);
  }
  if (scene_.screen) {
    if (t.device.empty()) t.device = "laser";
    t.screen = ScreenTruth{scene_.screen->corners_px, scene_.screen->screen_width,
                           scene_.screen->screen_height};
    CursorTruth c;
    if (const auto laser = laser_at(scene_, frame)) {
      c.laser_on = true;
      c.screen_px = *laser;
      c.camera_px = scene_.screen->to_camera(*laser);
      c.visible = scene_.camera.in_frame(c.camera_px);
    }
    t.cursor = c;
  }
  for (const Spot& d : scene_.distractors) t.distractors.push_back({{d.u, d.v}, d.diameter_px});
  if (scene_.device) {
    const MotionSample m = scene_.motion.at(time);
    for (const Led& light : scene_.device_lights) {
      const LedImage li = image_led(scene_, *scene_.device, light, m);
      if (li.truth.visible) t.distractors.push_back({li.truth.uv, li.truth.diameter_px});
    }
    if (scene_.desk)
      for (std::size_t i = 0; i < scene_.device->leds.size(); ++i) {
        if (!t.leds[i].on) continue;
        if (const auto r = desk_reflection(scene_, *scene_.device, scene_.device->leds[i], m))
          if (scene_.camera.in_frame({r->u, r->v}))
            t.distractors.push_back({{r->u, r->v}, r->diameter_px});
      }
  }
  return t;
}

int SyntheticCamera::light_spots(std::size_t k, const MotionSample& m, DrawnSpot (&out)[2]) const {
  const LedDevice& device = *scene_.device;
  const double psf = detail::defocused_psf(scene_.sensor.psf_sigma_px, scene_.defocus_radius_px);
  const bool is_led = k < device.leds.size();
  const Led& led = is_led ? device.leds[k] : scene_.device_lights[k - device.leds.size()];
  LedImage li = image_led(scene_, device, led, m);
  if (!is_led) li.truth.on = led.on;
  if (!li.truth.on || !li.truth.facing || !li.truth.in_front) return 0;
  // Each light's halo grain: fixed by the seed and its place on the device.
  li.spot.halo_grain_seed = detail::derive_seed(scene_.seed, 0x4861000ULL + k);
  out[0] = {li.spot, psf};
  if (!scene_.desk) return 1;
  const auto r = desk_reflection(scene_, device, led, m);
  if (!r) return 1;
  out[1] = {*r, std::sqrt(psf * psf + scene_.desk->blur_px * scene_.desk->blur_px)};
  return 2;
}

void SyntheticCamera::add_device(detail::SignalImage& signal, double t, double weight) const {
  const std::size_t lights = scene_.device->leds.size() + scene_.device_lights.size();
  const double readout = scene_.rolling_shutter_readout;
  const int rows = signal.height();
  DrawnSpot spots[2];
  for (std::size_t k = 0; k < lights; ++k) {
    if (readout == 0.0) {
      const int n = light_spots(k, scene_.motion.at(t), spots);
      for (int i = 0; i < n; ++i) signal.add_spot(spots[i].spot, spots[i].psf_sigma_px, weight);
      continue;
    }
    // The rows the light can touch while the rows are read out (its first, middle and last
    // row times: the motion is smooth over one frame), then each row at its own time.
    double lo = rows, hi = -1.0;
    for (const double dt : {-0.5 * readout, 0.0, 0.5 * readout}) {
      const int n = light_spots(k, scene_.motion.at(t + dt), spots);
      for (int i = 0; i < n; ++i) {
        const double reach = detail::SignalImage::reach(spots[i].spot, spots[i].psf_sigma_px);
        lo = std::min(lo, spots[i].spot.v - reach), hi = std::max(hi, spots[i].spot.v + reach);
      }
    }
    const int j0 = std::max(0, static_cast<int>(std::floor(std::max(lo, -1.0))));
    const int j1 = std::min(rows - 1, static_cast<int>(std::ceil(std::min(hi, 1.0 * rows))));
    for (int j = j0; j <= j1; ++j) {
      const double tj = t + detail::row_time_offset(readout, j, rows);
      const int n = light_spots(k, scene_.motion.at(tj), spots);
      for (int i = 0; i < n; ++i)
        signal.add_spot(spots[i].spot, spots[i].psf_sigma_px, weight, j, j);
    }
  }
}

SyntheticFrame SyntheticCamera::render(std::int64_t frame) const {
  return render(frame, static_cast<double>(frame));
}

SyntheticFrame SyntheticCamera::render(std::int64_t frame, double time) const {
  SyntheticFrame out;
  out.truth = truth(frame, time);
  const SensorModel& sensor = scene_.sensor;
  // One signal buffer per thread: rendering allocates nothing per frame after the first.
  thread_local std::unique_ptr<detail::SignalImage> buffer;
  if (!buffer || buffer->width() != scene_.camera.width() ||
      buffer->height() != scene_.camera.height())
    buffer = std::make_unique<detail::SignalImage>(scene_.camera.width(), scene_.camera.height());
  detail::SignalImage& signal = *buffer;
  if (scene_.flicker.depth > 0.0) {
    const std::vector<double> rows =
        detail::flicker_rows(scene_.flicker, scene_.fps, scene_.exposure_fraction,
                             scene_.rolling_shutter_readout, frame, signal.height());
    signal.fill_ambient(sensor, &rows);
  } else {
    signal.fill_ambient(sensor);
  }
  const double scale = sensor.exposure_scale;
  const double psf = detail::defocused_psf(sensor.psf_sigma_px, scene_.defocus_radius_px);

  if (scene_.screen) {
    const bool white = frame < scene_.screen_white_frames;
    detail::paint_screen(signal, *scene_.screen, white ? 0.0 : scene_.screen->content_contrast,
                         scale);
    if (laser_at(scene_, frame)) {
      const auto& c = out.truth.cursor->camera_px;
      signal.add_spot(
          {c.x, c.y, scene_.screen->laser_diameter_px, scene_.screen->laser_peak_dn, 0.05, 0.0},
          psf, scale);
    }
  }

  if (scene_.device) {
    const int n = scene_.motion_blur_samples;
    for (int s = 0; s < n; ++s) {
      const double t = n == 1 ? time : time + scene_.exposure_fraction * ((s + 0.5) / n - 0.5);
      add_device(signal, t, scale / n);
    }
  }

  for (const Spot& d : scene_.distractors) signal.add_spot(d, psf, scale);
  if (!vignetting_.empty()) cv::multiply(signal.signal(), vignetting_, signal.signal());
  for (const HotPixel& h : hot_) signal.signal().at<float>(h.y, h.x) += h.excess_dn;
  detail::apply_blooming(signal.signal(), scene_.blooming);

  detail::apply_sensor(signal.signal(), sensor,
                       detail::derive_seed(scene_.seed, static_cast<std::uint64_t>(frame)),
                       out.image);
  return out;
}

}  // namespace vg::synth
