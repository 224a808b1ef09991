#include "vg/protocol/mouse6d_protocol.hpp"

#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>

#include <opencv2/calib3d.hpp>

#include "vg/pose4/windowed_centroid.hpp"

namespace vg::protocol {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

detect::DetectParams detect_params() {
  detect::DetectParams p;
  p.threshold = 25;
  p.min_area = 2;
  p.max_area = 5000;
  p.max_targets = 64;
  return p;
}

double wrap_deg(double d) {
  d = std::fmod(d, 360.0);
  if (d > 180) d -= 360;
  if (d <= -180) d += 360;
  return d;
}

std::string fmt(double v, int digits) {
  if (!std::isfinite(v)) return "n/a";
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << v;
  return os.str();
}

}  // namespace

namespace {

cv::Mat camera_matrix(const Mouse6dSetup& setup) {
  return cv::Mat(mouse6d_scene(setup, synth::Motion{}).camera.camera_matrix, true);
}

cv::Mat distortion(const Mouse6dSetup& setup) {
  const auto d = mouse6d_scene(setup, synth::Motion{}).camera.distortion;
  return d.empty() ? cv::Mat::zeros(1, 5, CV_64F) : cv::Mat(d, true).reshape(1, 1).clone();
}

pose6::CameraModel calibrated_camera(const cv::Mat& k, const cv::Mat& dist) {
  auto cam = pose6::CameraModel::create(k, dist);
  if (!cam) throw std::invalid_argument("Mouse6dProcessor: " + cam.error());
  return cam.value();
}

}  // namespace

std::string Mouse6dSetup::label() const {
  std::ostringstream os;
  os << "calibrated, ";
  if (lens == Lens::Ideal)
    os << "ideal lens";
  else
    os << "k1=" << k1;
  return os.str();
}

synth::Scene mouse6d_scene(const Mouse6dSetup& setup, synth::Motion motion) {
  synth::Scene s;
  s.name = "protocol-mouse6d";
  std::vector<double> dist;
  if (setup.lens == Lens::Distorted) dist = {setup.k1, 0, 0, 0, 0};
  s.camera = synth::camera_from_hfov(setup.width, setup.height, setup.hfov_deg * kDeg, dist);
  s.sensor.read_noise_dn = setup.read_noise_dn;
  s.device = synth::mouse6d_device();
  s.motion = std::move(motion);
  s.seed = setup.seed;
  return s;
}

Mouse6dProcessor::Mouse6dProcessor(const Mouse6dSetup& setup)
    : detector_(detect_params()),
      identifier_(
          identify::default_pattern(), identify::IdentifyRules{},
          identify::CameraHint{{(setup.width - 1) / 2.0, (setup.height - 1) / 2.0}, 200, 5000}),
      geometry_(pose6::PatternGeometry::default_pattern()),
      k_(camera_matrix(setup)),
      dist_(distortion(setup)),
      solver_(calibrated_camera(k_, dist_)) {}

Mouse6dOutput Mouse6dProcessor::process(const cv::Mat& image) {
  Mouse6dOutput out;
  const detect::Detections d = detector_.detect(image);
  std::vector<identify::Blob> raw, undistorted;
  for (const detect::Target& t : d.targets) {
    identify::Blob b = identify::blob_from(t);
    if (const auto c = pose4::windowed_centroid(image, b.centroid, b.area)) b.centroid = *c;
    raw.push_back(b);
  }
  if (!raw.empty()) {
    // Identification on undistorted pixels: its rigidity test assumes a pinhole.
    std::vector<cv::Point2d> in, outp;
    for (const auto& b : raw) in.push_back(b.centroid);
    cv::undistortPoints(in, outp, k_, dist_, cv::noArray(), k_);
    undistorted = raw;
    for (std::size_t i = 0; i < raw.size(); ++i) undistorted[i].centroid = outp[i];
  }
  out.identification = identifier_.identify(undistorted);
  if (!out.identification.identified()) {
    out.failure = std::string(identify::to_string(out.identification.status));
    return out;
  }
  pose6::LedObservations seen;
  const auto& leds = identifier_.pattern().leds();
  for (std::size_t i = 0; i < leds.size(); ++i) {
    const int b = out.identification.blob_of_led[i];
    if (b < 0) continue;
    static constexpr std::array<const char*, pose6::kLedCount> kNames{"L1", "L2", "L3",
                                                                      "L4", "L5", "Lt"};
    for (int k = 0; k < pose6::kLedCount; ++k)
      if (leds[i].name == kNames[k])
        seen.px[k] = Eigen::Vector2d(raw[b].centroid.x, raw[b].centroid.y);
  }
  const auto points = pose6::correspondences(geometry_, seen, true);
  if (!points) {
    out.failure = points.error();
    return out;
  }
  auto pose = solver_.solve(points.value());
  if (!pose) {
    out.failure = pose.error();
    return out;
  }
  out.pose = pose.value();
  return out;
}

synth::GridSpec mouse6d_grid(std::vector<double> depths_m, double angle_deg, int frames_per_point) {
  synth::GridSpec g;
  g.points = 5;
  // The tilted 80 x 60 mm pattern stays inside the 37-degree view at 25 cm.
  g.half_extent_x_m = 0.03;
  g.half_extent_y_m = 0.02;
  g.depths_m = std::move(depths_m);
  g.rx_deg = g.ry_deg = g.rz_deg = angle_deg;
  g.frames_per_point = frames_per_point;
  return g;
}

Accuracy6 measure_accuracy6(const Mouse6dSetup& setup, const synth::GridSpec& grid) {
  const synth::SyntheticCamera camera(mouse6d_scene(setup, synth::grid_motion(grid)));
  Mouse6dProcessor processor(setup);
  Accuracy6 a;
  for (std::int64_t k = 0; k < camera.scene().frame_count(); ++k) {
    const synth::SyntheticFrame f = camera.render(k);
    const Mouse6dOutput o = processor.process(f.image);
    ++a.frames;
    if (!o.pose) {
      ++a.lost;
      continue;
    }
    const Eigen::Vector3d e = o.pose->position_m - f.truth.pose->t;
    a.x.add(e.x());
    a.y.add(e.y());
    a.z.add(e.z());
    const auto t = f.truth.pose->euler_deg();
    a.rx.add(wrap_deg(o.pose->euler_deg.x() - t[0]));
    a.ry.add(wrap_deg(o.pose->euler_deg.y() - t[1]));
    a.rz.add(wrap_deg(o.pose->euler_deg.z() - t[2]));
  }
  return a;
}

TriggerTiming measure_trigger(const Mouse6dSetup& setup, int frames, int confirm_frames) {
  synth::LissajousSpec path;
  path.centre = synth::Pose::from_euler_deg(10, -10, 30, {0, 0, 0.3});
  path.amplitude_m = {0.03, 0.02, 0.05};
  path.angle_amplitude_deg = {15, 15, 40};
  path.trigger_period = 120;
  path.trigger_on = 30;
  const synth::SyntheticCamera camera(mouse6d_scene(setup, synth::lissajous_motion(path, frames)));
  Mouse6dProcessor processor(setup);
  identify::TriggerDebouncer debouncer(confirm_frames);
  TriggerTiming t;
  bool truth_pressed = false;
  std::int64_t truth_change = -1;
  for (std::int64_t k = 0; k < frames; ++k) {
    const synth::SyntheticFrame f = camera.render(k);
    if (f.truth.trigger != truth_pressed) {
      truth_pressed = f.truth.trigger;
      truth_change = k;
      ++(truth_pressed ? t.true_presses : t.true_releases);
    }
    const Mouse6dOutput o = processor.process(f.image);
    std::optional<bool> lit;
    if (o.identification.identified()) lit = o.identification.trigger_lit;
    if (const auto e = debouncer.update(k, lit)) {
      ++(e->pressed ? t.presses : t.releases);
      if (e->pressed != truth_pressed || truth_change < 0)
        ++t.spurious;
      else
        t.worst_delay_frames =
            std::max(t.worst_delay_frames, static_cast<int>(e->frame - truth_change));
    }
  }
  return t;
}

void write_mouse6d_markdown(const std::vector<std::pair<Mouse6dSetup, Accuracy6>>& results,
                            const synth::GridSpec& grid, std::ostream& out,
                            const std::string& command) {
  std::ostringstream depths;
  for (std::size_t i = 0; i < grid.depths_m.size(); ++i)
    depths << (i ? ", " : "") << fmt(grid.depths_m[i] * 100, 0) << " cm";
  out << "# 6-DOF mouse: measurement protocol on the synthetic camera (calibrated mode)\n\n"
      << "Reproduce with `" << command << "`.\n\n"
      << "Camera: 640x480, 37° FOV, read noise σ 2 DN, shot noise, PSF σ 0.6 px. Device: the "
         "default pattern (vg::synth::mouse6d_device, 3 mm LEDs). Processing: vg::detect blobs, "
         "windowed centroid, vg::identify (on undistorted points), vg::pose6 calibrated pose "
         "(IPPE + LM) given the true intrinsics and distortion. Grid: 5 x 5 positions over "
         "±30 x ±20 mm at "
      << depths.str() << ", RX = RY = RZ = " << fmt(grid.rx_deg, 0) << "°, "
      << grid.frames_per_point << " frame(s) each; worst |error| (RMS).\n\n"
      << "| | Thesis (Table 5.1, 30 cm) |";
  for (const auto& r : results) out << " " << r.first.label() << " |";
  out << "\n|---|---|";
  for (std::size_t i = 0; i < results.size(); ++i) out << "---|";
  out << "\n";
  auto row = [&](const char* name, const char* thesis, auto get, double scale, int digits,
                 const char* unit) {
    out << "| " << name << " | " << thesis << " |";
    for (const auto& r : results) {
      const ErrorStats& e = get(r.second);
      out << " ±" << fmt(e.worst * scale, digits) << unit << " (" << fmt(e.rms * scale, digits)
          << ") |";
    }
    out << "\n";
  };
  row(
      "X", "±6 mm", [](const Accuracy6& a) -> const ErrorStats& { return a.x; }, 1e3, 3, " mm");
  row(
      "Y", "±3 mm", [](const Accuracy6& a) -> const ErrorStats& { return a.y; }, 1e3, 3, " mm");
  row(
      "Z", "±8 mm", [](const Accuracy6& a) -> const ErrorStats& { return a.z; }, 1e3, 3, " mm");
  row(
      "RX", "±11°", [](const Accuracy6& a) -> const ErrorStats& { return a.rx; }, 1, 3, "°");
  row(
      "RY", "±11°", [](const Accuracy6& a) -> const ErrorStats& { return a.ry; }, 1, 3, "°");
  row(
      "RZ", "±3°", [](const Accuracy6& a) -> const ErrorStats& { return a.rz; }, 1, 3, "°");
  out << "| lost frames | |";
  for (const auto& r : results) out << " " << r.second.lost << "/" << r.second.frames << " |";
  out << "\n";
}

}  // namespace vg::protocol
