#include "vg/protocol/mouse6d_protocol.hpp"
#include "report_format.hpp"
#include "setup_scene.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>

#include "vg/detect/windowed_centroid.hpp"
#include "vg/filter/one_euro_pose_filter.hpp"
#include "vg/synth/spot_crb.hpp"

namespace vg::protocol {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

double wrap_deg(double d) {
  d = std::fmod(d, 360.0);
  if (d > 180) d -= 360;
  if (d <= -180) d += 360;
  return d;
}

using report::fmt;

}  // namespace

std::string Mouse6dSetup::label() const {
  std::ostringstream os;
  os << (mode == PoseMode::Autocal ? "auto-calibrated, " : "calibrated, ");
  write_lens_label(os, lens, k1);
  if (centre == CentreMethod::SpotFit) os << ", spot fit";
  if (!noise) os << ", noise-free";
  return os.str();
}

synth::Scene mouse6d_scene(const Mouse6dSetup& setup, synth::Motion motion) {
  synth::Scene s = setup_scene("protocol-mouse6d", setup, std::move(motion));
  s.sensor.noise = setup.noise;
  s.device = synth::mouse6d_device();
  return s;
}

device::Mouse6dProcessing mouse6d_processing(const Mouse6dSetup& setup) {
  device::Mouse6dProcessing p = device::default_mouse6d_processing();
  p.autocal = setup.mode == PoseMode::Autocal;
  p.filter = filter::PoseFilterKind::None;
  if (setup.centre == CentreMethod::SpotFit) {
    p.centre = device::CentreRefinement::SpotFit;
    // The sensor's noise model (a real camera's comes from a static sequence: variance
    // against mean level).
    const synth::SensorModel sensor = mouse6d_scene(setup, synth::Motion{}).sensor;
    p.spot_fit.read_noise_dn = sensor.noise ? sensor.read_noise_dn : 0.5;
    p.spot_fit.electrons_per_dn = sensor.noise ? sensor.electrons_per_dn : 0.0;
  } else {
    p.centre = device::CentreRefinement::Windowed;
  }
  return p;
}

device::CameraSource mouse6d_camera(const Mouse6dSetup& setup) {
  // Auto-calibrated mode knows only the FOV (thesis); calibrated mode the renderer's camera.
  if (setup.mode == PoseMode::Autocal) return device::CameraSource::from_fov(setup.hfov_deg);
  return device::CameraSource::from_model(mouse6d_scene(setup, synth::Motion{}).camera,
                                          "synthetic");
}

Mouse6dProcessor::Mouse6dProcessor(const Mouse6dSetup& setup)
    : device_(mouse6d_camera(setup), mouse6d_processing(setup)) {}

Mouse6dOutput Mouse6dProcessor::process(const cv::Mat& image) {
  const std::int64_t index = frame_++;
  const device::Mouse6dResult r =
      device_.process(Frame{image, index, static_cast<Nanos>(index * 1'000'000'000LL / 60), ""});
  Mouse6dOutput out;
  out.identification = r.identification;
  out.blobs = static_cast<int>(r.blobs.size());
  if (r.tracking() && r.raw_pose)
    out.pose = r.raw_pose;
  else
    out.failure = r.failure.empty() ? std::string("lost") : r.failure;
  return out;
}

synth::GridSpec mouse6d_grid(std::vector<double> depths_m, double angle_deg, int frames_per_point) {
  synth::GridSpec g;
  g.points = 5;
  g.half_extent_x_m = 0.03;
  g.half_extent_y_m = 0.02;
  g.extent_reference_depth_m = 0.30;
  g.depths_m = std::move(depths_m);
  g.rx_deg = g.ry_deg = g.rz_deg = angle_deg;
  g.frames_per_point = frames_per_point;
  return g;
}

namespace {

std::array<double, 6> pose_error(const pose6::Pose6& p, const synth::Pose& truth) {
  const Eigen::Vector3d e = p.position_m - truth.t;
  const auto t = truth.euler_deg();
  return {e.x(),
          e.y(),
          e.z(),
          wrap_deg(p.euler_deg.x() - t[0]),
          wrap_deg(p.euler_deg.y() - t[1]),
          wrap_deg(p.euler_deg.z() - t[2])};
}

std::array<double, 6> pose_error(const Eigen::Vector3d& position, const Eigen::Matrix3d& r,
                                 const synth::Pose& truth) {
  auto p = pose6::make_pose(r, position);
  if (!p) return {kNaN, kNaN, kNaN, kNaN, kNaN, kNaN};
  return pose_error(p.value(), truth);
}

// Mean and standard deviation of one position's errors.
struct PositionErrors {
  std::array<double, 6> sum{}, sum2{};
  int n{0};
  void add(const std::array<double, 6>& e) {
    for (std::size_t i = 0; i < 6; ++i) sum[i] += e[i], sum2[i] += e[i] * e[i];
    ++n;
  }
  std::array<double, 6> mean() const {
    std::array<double, 6> m{};
    for (std::size_t i = 0; i < 6; ++i) m[i] = sum[i] / n;
    return m;
  }
  double var(std::size_t i) const {
    if (n < 2) return 0;
    const double m = sum[i] / n;
    return std::max(0.0, (sum2[i] - n * m * m) / (n - 1));
  }
};

void warm_up(Mouse6dProcessor& processor, const synth::SyntheticCamera& camera, int passes) {
  if (!processor.autocal()) return;
  for (int p = 0; p < passes; ++p)
    for (std::int64_t k = 0; k < camera.scene().frame_count(); ++k)
      processor.process(camera.render(k).image);
}

}  // namespace

std::array<double, 6> pose_crb(const synth::Scene& scene, const synth::FrameTruth& truth) {
  std::array<double, 6> out;
  out.fill(kNaN);
  if (!truth.pose || !scene.device) return out;
  const synth::Pose& pose = *truth.pose;
  const auto e = pose.euler_deg();
  // Parameters: t (m) and the Euler angles (deg), as the protocol reports them.
  auto project = [&](const synth::Led& led, const std::array<double, 6>& d) {
    const synth::Pose q = synth::Pose::from_euler_deg(e[0] + d[3], e[1] + d[4], e[2] + d[5],
                                                      pose.t + Eigen::Vector3d(d[0], d[1], d[2]));
    return scene.camera.project_in_front(q.apply(led.position_m));
  };
  Eigen::Matrix<double, 6, 6> fisher = Eigen::Matrix<double, 6, 6>::Zero();
  int used = 0;
  for (const synth::Led& led : scene.device->leds) {
    const synth::LedTruth* lt = truth.led(led.name);
    if (!lt || !lt->visible) continue;
    const double r = lt->diameter_px / 2;
    const double level = lt->flux_dn / (std::numbers::pi * r * r * (1 + scene.led_halo_fraction) *
                                        scene.sensor.exposure_scale);
    const synth::SpotCentreBound b = synth::spot_centre_crb(
        {lt->uv.x, lt->uv.y, lt->diameter_px, level, scene.led_halo_fraction, 0.0}, scene.sensor);
    Eigen::Matrix<double, 2, 6> j;
    for (int k = 0; k < 6; ++k) {
      std::array<double, 6> dp{}, dm{};
      const double h = k < 3 ? 1e-6 : 1e-4;
      dp[static_cast<std::size_t>(k)] = h;
      dm[static_cast<std::size_t>(k)] = -h;
      const auto a = project(led, dp), c = project(led, dm);
      if (!a || !c) return out;
      j(0, k) = (a->x - c->x) / (2 * h);
      j(1, k) = (a->y - c->y) / (2 * h);
    }
    const Eigen::Vector2d w(1 / (b.sigma_u_px * b.sigma_u_px), 1 / (b.sigma_v_px * b.sigma_v_px));
    fisher += j.transpose() * w.asDiagonal() * j;
    ++used;
  }
  if (used < 4) return out;
  const Eigen::Matrix<double, 6, 6> cov = fisher.inverse();
  for (int k = 0; k < 6; ++k) out[static_cast<std::size_t>(k)] = std::sqrt(cov(k, k));
  return out;
}

namespace {

// What measure_accuracy6 gathers over the frames of one grid position, and over the grid.
class AccuracyTally {
 public:
  explicit AccuracyTally(Accuracy6& a) : a_(a) {}

  // The device is set down at the next position: closes the previous one; `crb` is the new
  // position's Cramér-Rao bound.
  void next_position(const std::array<double, 6>& crb) {
    close_position();
    ++a_.positions;
    for (std::size_t i = 0; i < 6; ++i) {
      crb2_sum_[i] += crb[i] * crb[i];
      a_.crb_worst[i] = std::max(a_.crb_worst[i], crb[i]);
    }
  }
  void lost() {
    ++a_.lost;
    last_filtered_.reset();
  }
  // One tracked frame: its raw error and the filtered output's error.
  void tracked(const std::array<double, 6>& e, bool centred,
               const std::array<double, 6>& filtered_error) {
    a_.x.add(e[0]);
    a_.y.add(e[1]);
    a_.z.add(e[2]);
    if (centred) a_.z_centred.add(e[2]);
    a_.rx.add(e[3]);
    a_.ry.add(e[4]);
    a_.rz.add(e[5]);
    pos_.add(e);
    last_filtered_ = filtered_error;
  }
  void finish() {
    close_position();
    for (std::size_t i = 0; i < 6; ++i) {
      a_.noise_std[i] =
          a_.bias.axis[i].count ? std::sqrt(noise_var_sum_[i] / a_.bias.axis[i].count) : 0;
      a_.crb_rms[i] = a_.positions ? std::sqrt(crb2_sum_[i] / a_.positions) : 0;
    }
  }

 private:
  void close_position() {
    if (pos_.n > 0) {
      a_.bias.add(pos_.mean());
      for (std::size_t i = 0; i < 6; ++i) noise_var_sum_[i] += pos_.var(i);
    }
    if (last_filtered_) a_.filtered.add(*last_filtered_);
    pos_ = PositionErrors{};
    last_filtered_.reset();
  }

  Accuracy6& a_;
  PositionErrors pos_;
  std::array<double, 6> noise_var_sum_{}, crb2_sum_{};
  std::optional<std::array<double, 6>> last_filtered_;
};

}  // namespace

Accuracy6 measure_accuracy6(const Mouse6dSetup& setup, const synth::GridSpec& grid,
                            int warmup_passes) {
  const synth::SyntheticCamera camera(mouse6d_scene(setup, synth::grid_motion(grid)));
  Mouse6dProcessor processor(setup);
  warm_up(processor, camera, warmup_passes);
  filter::OneEuroPoseFilter pose_filter;
  Accuracy6 a;
  AccuracyTally tally(a);
  const int fpp = grid.frames_per_point;
  const std::int64_t per_plane = static_cast<std::int64_t>(grid.points) * grid.points;
  for (std::int64_t k = 0; k < camera.scene().frame_count(); ++k) {
    if (k % fpp == 0) {
      pose_filter.reset();  // the device is set down at the next position
      tally.next_position(pose_crb(camera.scene(), camera.truth(k)));
    }
    const synth::SyntheticFrame f = camera.render(k);
    const Mouse6dOutput o = processor.process(f.image);
    ++a.frames;
    if (!o.pose) {
      tally.lost();
      pose_filter.reset();
      continue;
    }
    const filter::PoseSample s = pose_filter.apply(
        {f.truth.stamp_ns, o.pose->position_m, Eigen::Quaterniond(o.pose->rotation)});
    tally.tracked(
        pose_error(*o.pose, *f.truth.pose), (k / fpp) % per_plane == per_plane / 2,
        pose_error(s.position_m, s.orientation.normalized().toRotationMatrix(), *f.truth.pose));
  }
  tally.finish();
  if (const auto* ac = processor.autocal())
    if (const auto f = ac->focal().estimate()) {
      a.focal_px = 0.5 * (f->fu + f->fv);
      a.focal_error = a.focal_px / camera.scene().camera.fx() - 1;
    }
  return a;
}

ErrorAlongX measure_error_along_x(const Mouse6dSetup& setup, const std::vector<double>& x_m,
                                  double angle_deg, int frames_per_point, int warmup_passes) {
  Mouse6dProcessor processor(setup);
  {
    const synth::SyntheticCamera grid_camera(
        mouse6d_scene(setup, synth::grid_motion(mouse6d_grid({0.25, 0.30, 0.35}, angle_deg))));
    warm_up(processor, grid_camera, warmup_passes);
  }
  const auto n = static_cast<std::int64_t>(x_m.size());
  const int fpp = frames_per_point;
  synth::Motion line("x-line", n * fpp, [x_m, fpp, angle_deg](double t) {
    const auto i = std::clamp<std::int64_t>(static_cast<std::int64_t>(t) / fpp, 0,
                                            static_cast<std::int64_t>(x_m.size()) - 1);
    return synth::MotionSample{
        synth::Pose::from_euler_deg(angle_deg, angle_deg, angle_deg,
                                    {x_m[static_cast<std::size_t>(i)], 0.0, 0.30}),
        false};
  });
  const synth::SyntheticCamera camera(mouse6d_scene(setup, line));
  ErrorAlongX out;
  for (std::int64_t i = 0; i < n; ++i) {
    PositionErrors pos;
    int lost = 0;
    for (int f = 0; f < fpp; ++f) {
      const synth::SyntheticFrame fr = camera.render(i * fpp + f);
      const Mouse6dOutput o = processor.process(fr.image);
      if (o.pose)
        pos.add(pose_error(*o.pose, *fr.truth.pose));
      else
        ++lost;
    }
    out.x_m.push_back(x_m[static_cast<std::size_t>(i)]);
    out.mean_error.push_back(pos.n ? pos.mean()
                                   : std::array<double, 6>{kNaN, kNaN, kNaN, kNaN, kNaN, kNaN});
    out.lost.push_back(lost);
  }
  return out;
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

namespace {

using Mouse6dResults = std::vector<std::pair<Mouse6dSetup, Accuracy6>>;

constexpr std::array<const char*, 6> kAxis{"X", "Y", "Z", "RX", "RY", "RZ"};
constexpr std::array<const char*, 6> kThesis{"±6 mm", "±3 mm", "±8 mm", "±11°", "±11°", "±3°"};
double axis_scale(std::size_t i) { return i < 3 ? 1e3 : 1.0; }
const char* axis_unit(std::size_t i) { return i < 3 ? " mm" : "°"; }

void write_setup(const synth::GridSpec& grid, std::ostream& out, const std::string& command) {
  std::ostringstream depths;
  for (std::size_t i = 0; i < grid.depths_m.size(); ++i)
    depths << (i ? ", " : "") << fmt(grid.depths_m[i] * 100, 0) << " cm";
  out << "# 6-DOF mouse: measurement protocol on the synthetic camera (Table 5.1)\n\n"
      << "Reproduce with `" << command << "`.\n\n"
      << "Camera: 640x480, 37° FOV, read noise σ 2 DN, shot noise 4 e-/DN, PSF σ 0.6 px. "
         "Device: the default pattern (vg::synth::mouse6d_device, 3 mm LEDs). Processing: "
         "the tracker's device::Mouse6dProcessor: vg::detect blobs, spot centre "
         "(detect::windowed_centroid, the tracker's default, or detect::fit_spot where marked "
         "'spot fit'), vg::identify, vg::pose6: "
         "calibrated (IPPE + LM on every LED seen, the true intrinsics and distortion) or "
         "auto-calibrated (the thesis's method, no camera file: homography of the LEDs seen, "
         "focal learnt over one warm-up pass of the grid, principal point at the image "
         "centre). "
         "Grid: 5 x 5 positions over ±30 x ±20 mm at 30 cm, scaled with depth (±25 x ±16.7 mm "
         "at 25 cm, so the pattern stays in view), at "
      << depths.str() << ", RX = RY = RZ = " << fmt(grid.rx_deg, 0) << "°, "
      << grid.frames_per_point << " frame(s) each.\n\n";
}

// A table's header: one column per setup.
void write_header(const Mouse6dResults& results, const char* first, std::ostream& out) {
  out << "| " << first << " | Thesis (Table 5.1, 30 cm) |";
  for (const auto& r : results) out << " " << r.first.label() << " |";
  out << "\n|---|---|";
  for (std::size_t i = 0; i < results.size(); ++i) out << "---|";
  out << "\n";
}

// One row per axis: worst |error| (RMS) of `stats(accuracy, axis)`.
template <class Stats>
void write_error_rows(const Mouse6dResults& results, std::ostream& out, Stats stats) {
  for (std::size_t i = 0; i < 6; ++i) {
    out << "| " << kAxis[i] << " | " << kThesis[i] << " |";
    for (const auto& r : results) {
      const ErrorStats& e = stats(r.second, i);
      out << " ±" << fmt(e.worst * axis_scale(i), 3) << axis_unit(i) << " ("
          << fmt(e.rms * axis_scale(i), 3) << ") |";
    }
    out << "\n";
  }
}

void write_raw_table(const Mouse6dResults& results, std::ostream& out) {
  out << "## Per frame, raw (`--filter none`): worst |error| (RMS)\n\n";
  write_header(results, "", out);
  write_error_rows(results, out, [](const Accuracy6& a, std::size_t i) -> const ErrorStats& {
    return *a.raw()[i];
  });
  out << "| Z, centred in the image | ±8 mm (when centred) |";
  for (const auto& r : results)
    out << " ±" << fmt(r.second.z_centred.worst * 1e3, 3) << " mm ("
        << fmt(r.second.z_centred.rms * 1e3, 3) << ") |";
  out << "\n| lost frames | |";
  for (const auto& r : results) out << " " << r.second.lost << "/" << r.second.frames << " |";
  out << "\n| focal estimate | first frame, fixed |";
  for (const auto& r : results)
    out << " "
        << (r.first.mode == PoseMode::Autocal
                ? fmt(r.second.focal_px, 1) + " px (" + fmt(100 * r.second.focal_error, 2) + "%)"
                : std::string("calibrated"))
        << " |";
}

void write_filtered_table(const Mouse6dResults& results, std::ostream& out) {
  out << "\n\n## The tracker's default output (One Euro filter, default parameters), settled: "
         "the last frame at each static position: worst |error| (RMS)\n\n";
  write_header(results, "", out);
  write_error_rows(results, out, [](const Accuracy6& a, std::size_t i) -> const ErrorStats& {
    return a.filtered.axis[i];
  });
}

void write_error_sources(const Mouse6dResults& results, std::ostream& out) {
  out << "\n## Where the error comes from: per-position bias (worst |mean error| over the "
         "positions; its own noise is std/√N), noise (RMS of the per-position std) and the "
         "Cramér-Rao bound of the calibrated pose (RMS over positions / worst)\n\n";
  write_header(results, "bias worst / noise std / CRB", out);
  for (std::size_t i = 0; i < 6; ++i) {
    out << "| " << kAxis[i] << " | |";
    for (const auto& r : results) {
      const Accuracy6& a = r.second;
      const double scale = axis_scale(i);
      out << " " << fmt(a.bias.axis[i].worst * scale, 3) << " / " << fmt(a.noise_std[i] * scale, 3)
          << " / " << fmt(a.crb_rms[i] * scale, 3) << " (" << fmt(a.crb_worst[i] * scale, 3) << ")"
          << axis_unit(i) << " |";
    }
    out << "\n";
  }
}

}  // namespace

void write_mouse6d_markdown(const std::vector<std::pair<Mouse6dSetup, Accuracy6>>& results,
                            const synth::GridSpec& grid, std::ostream& out,
                            const std::string& command) {
  write_setup(grid, out, command);
  write_raw_table(results, out);
  write_filtered_table(results, out);
  write_error_sources(results, out);
}

namespace {

using ErrorSeries = std::vector<std::pair<std::string, ErrorAlongX>>;

// The figure's geometry: each panel kW x kH, the plot inset by the margins.
constexpr int kW = 720, kH = 300, kLeft = 70, kRight = 20, kTop = 30, kBottom = 45;
constexpr std::array<const char*, 4> kColour{"#d62728", "#1f77b4", "#2ca02c", "#9467bd"};

struct SvgPanel {
  std::size_t axis;
  double scale;
  const char* title;
};

// Panel `p`'s mapping from X (mm) and the error to SVG coordinates.
struct PanelFrame {
  int y0;
  double x_lo, x_hi, lo, hi;
  double px(double x) const { return kLeft + (x - x_lo) / (x_hi - x_lo) * (kW - kLeft - kRight); }
  double py(double v) const { return y0 + kTop + (hi - v) / (hi - lo) * (kH - kTop - kBottom); }
};

PanelFrame panel_frame(const ErrorSeries& series, const SvgPanel& pn, std::size_t p, double x_lo,
                       double x_hi) {
  double lo = 0, hi = 0;
  for (const auto& s : series)
    for (const auto& e : s.second.mean_error)
      if (std::isfinite(e[pn.axis]))
        lo = std::min(lo, e[pn.axis] * pn.scale), hi = std::max(hi, e[pn.axis] * pn.scale);
  const double pad = 0.1 * std::max(hi - lo, 1e-3);
  return PanelFrame{static_cast<int>(p) * kH, x_lo, x_hi, lo - pad, hi + pad};
}

void write_panel_axes(const SvgPanel& pn, const PanelFrame& f, std::ostream& out) {
  const int y0 = f.y0;
  out << "<text x=\"" << kLeft << "\" y=\"" << y0 + 18 << "\" font-weight=\"bold\">" << pn.title
      << "</text>\n";
  out << "<rect x=\"" << kLeft << "\" y=\"" << y0 + kTop << "\" width=\"" << kW - kLeft - kRight
      << "\" height=\"" << kH - kTop - kBottom << "\" fill=\"none\" stroke=\"black\"/>\n";
  out << "<line x1=\"" << kLeft << "\" x2=\"" << kW - kRight << "\" y1=\"" << f.py(0) << "\" y2=\""
      << f.py(0) << "\" stroke=\"#999\" stroke-dasharray=\"4 3\"/>\n";
  for (int t = 0; t <= 4; ++t) {
    const double v = f.lo + (f.hi - f.lo) * t / 4, x = f.x_lo + (f.x_hi - f.x_lo) * t / 4;
    out << "<text x=\"" << kLeft - 6 << "\" y=\"" << f.py(v) + 4 << "\" text-anchor=\"end\">"
        << fmt(v, 2) << "</text>\n";
    out << "<text x=\"" << f.px(x) << "\" y=\"" << y0 + kH - kBottom + 16
        << "\" text-anchor=\"middle\">" << fmt(x, 0) << "</text>\n";
  }
  out << "<text x=\"" << (kLeft + kW - kRight) / 2 << "\" y=\"" << y0 + kH - 8
      << "\" text-anchor=\"middle\">X (mm)</text>\n";
}

void write_panel_series(const ErrorSeries& series, const SvgPanel& pn, const PanelFrame& f,
                        std::ostream& out) {
  for (std::size_t s = 0; s < series.size(); ++s) {
    const char* colour = kColour[s % kColour.size()];
    out << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"2\" points=\"";
    const ErrorAlongX& e = series[s].second;
    for (std::size_t i = 0; i < e.x_m.size(); ++i)
      if (std::isfinite(e.mean_error[i][pn.axis]))
        out << f.px(e.x_m[i] * 1e3) << "," << f.py(e.mean_error[i][pn.axis] * pn.scale) << " ";
    out << "\"/>\n";
    for (std::size_t i = 0; i < e.x_m.size(); ++i)
      if (std::isfinite(e.mean_error[i][pn.axis]))
        out << "<circle cx=\"" << f.px(e.x_m[i] * 1e3) << "\" cy=\""
            << f.py(e.mean_error[i][pn.axis] * pn.scale) << "\" r=\"3\" fill=\"" << colour
            << "\"/>\n";
    out << "<text x=\"" << kLeft + 10 << "\" y=\"" << f.y0 + kTop + 16 + 15 * static_cast<int>(s)
        << "\" fill=\"" << colour << "\">" << series[s].first << "</text>\n";
  }
}

}  // namespace

void write_error_along_x_svg(const std::vector<std::pair<std::string, ErrorAlongX>>& series,
                             std::ostream& out) {
  // Two panels (Figure 5.3 of the thesis and its orientation twin): X error (mm) and RX
  // error (deg) against X (mm).
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kW << "\" height=\"" << 2 * kH
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" "
         "fill=\"white\"/>\n";
  const std::array<SvgPanel, 2> panels{
      SvgPanel{0, 1e3, "X error (mm) against X, Z = 30 cm, Y = 0"},
      SvgPanel{3, 1.0, "RX error (deg) against X, Z = 30 cm, Y = 0"}};
  double x_lo = 1e9, x_hi = -1e9;
  for (const auto& s : series)
    for (double x : s.second.x_m) x_lo = std::min(x_lo, x * 1e3), x_hi = std::max(x_hi, x * 1e3);
  if (!(x_hi > x_lo)) x_lo -= 1, x_hi += 1;
  for (std::size_t p = 0; p < panels.size(); ++p) {
    const PanelFrame f = panel_frame(series, panels[p], p, x_lo, x_hi);
    write_panel_axes(panels[p], f, out);
    write_panel_series(series, panels[p], f, out);
  }
  out << "</svg>\n";
}

void write_error_along_x_markdown(const std::vector<std::pair<std::string, ErrorAlongX>>& series,
                                  std::ostream& out) {
  out << "| X (mm) |";
  for (const auto& s : series) out << " " << s.first << ": X / Z err (mm), RX / RY err (°) |";
  out << "\n|---|";
  for (std::size_t i = 0; i < series.size(); ++i) out << "---|";
  out << "\n";
  if (series.empty()) return;
  for (std::size_t i = 0; i < series.front().second.x_m.size(); ++i) {
    out << "| " << fmt(series.front().second.x_m[i] * 1e3, 1) << " |";
    for (const auto& s : series) {
      const auto& e = s.second.mean_error[i];
      out << " " << fmt(e[0] * 1e3, 3) << " / " << fmt(e[2] * 1e3, 3) << ", " << fmt(e[3], 3)
          << " / " << fmt(e[4], 3) << " |";
    }
    out << "\n";
  }
}

void write_mouse6d_report(const Mouse6dReportOptions& o, std::ostream& md, std::ostream& svg,
                          const std::string& command) {
  const synth::GridSpec grid = mouse6d_grid({0.25, 0.30, 0.35}, 20.0, o.frames_per_point);
  auto setup = [&](Lens lens, PoseMode mode, CentreMethod centre, bool noise) {
    Mouse6dSetup s;
    s.lens = lens;
    s.mode = mode;
    s.centre = centre;
    s.noise = noise;
    s.seed = o.seed;
    return s;
  };
  using enum PoseMode;
  using enum CentreMethod;
  const std::vector<Mouse6dSetup> setups{setup(Lens::Distorted, Calibrated, SpotFit, true),
                                         setup(Lens::Ideal, Calibrated, SpotFit, true),
                                         setup(Lens::Distorted, Calibrated, Windowed, true),
                                         setup(Lens::Distorted, Calibrated, SpotFit, false),
                                         setup(Lens::Distorted, Autocal, SpotFit, true),
                                         setup(Lens::Ideal, Autocal, SpotFit, true)};
  std::vector<std::pair<Mouse6dSetup, Accuracy6>> results;
  for (const auto& s : setups) {
    synth::GridSpec g = grid;
    if (!s.noise) g.frames_per_point = 1;  // noise-free frames repeat exactly
    results.emplace_back(s, measure_accuracy6(s, g));
  }
  write_mouse6d_markdown(results, grid, md, command);

  std::vector<double> xs;
  // Every LED stays fully in view over +-40 mm at 30 cm with the 20-degree tilts.
  for (int i = -8; i <= 8; ++i) xs.push_back(0.005 * i);
  std::vector<std::pair<std::string, ErrorAlongX>> along;
  for (const auto& s : {setups[4], setups[0], setups[5], setups[1]})
    along.emplace_back(s.label(), measure_error_along_x(s, xs, 20.0, o.frames_per_point));
  md << "\n## Auto-calibrated against calibrated along X (the thesis's Figure 5.3)\n\n"
     << "Z = 30 cm, Y = 0, RX = RY = RZ = 20°, mean of " << o.frames_per_point
     << " frames per X; plot: mouse6d-error-along-x.svg.\n\n";
  write_error_along_x_markdown(along, md);
  write_error_along_x_svg(along, svg);

  for (int confirm : {1, 2}) {
    const auto t = measure_trigger(setups[0], 360, confirm);
    md << "\nTrigger (moving device, button held 30 of every 120 frames, 360 frames, confirm "
       << confirm << "): presses " << t.presses << "/" << t.true_presses << ", releases "
       << t.releases << "/" << t.true_releases << ", worst delay " << t.worst_delay_frames
       << " frame(s) after the frame showing the change, spurious edges " << t.spurious << ".\n";
  }
}

}  // namespace vg::protocol
