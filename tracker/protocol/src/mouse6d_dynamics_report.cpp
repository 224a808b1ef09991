#include "vg/protocol/mouse6d_dynamics_report.hpp"
#include "report_format.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace vg::protocol {
namespace {

using report::fmt;

std::string mm(double m, int digits = 4) { return fmt(m * 1e3, digits); }

std::string case_label(const StaticCase6& c) {
  std::ostringstream os;
  os << c.name << " (" << fmt(c.position_m.z() * 100, 0) << " cm, " << fmt(c.euler_deg[0], 0) << "/"
     << fmt(c.euler_deg[1], 0) << "/" << fmt(c.euler_deg[2], 0) << "°)";
  return os.str();
}

std::string interval(double lo, double hi, double scale, int digits, const char* unit) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return "does not hold";
  return fmt(lo * scale, digits) + unit + " … " + fmt(hi * scale, digits) + unit;
}

// Largest peak-to-peak of the three position (first = 0) or angle (first = 3) outputs.
double worst_peak_to_peak(const Spread6& s, int first) {
  return std::max(
      {s.axis[first].peak_to_peak, s.axis[first + 1].peak_to_peak, s.axis[first + 2].peak_to_peak});
}

const char* axis_name(int a) {
  static constexpr const char* kNames[] = {"RX", "RY", "RZ"};
  return kNames[a];
}

}  // namespace

std::vector<StaticCase6> default_jitter_cases() {
  return {
      {"reference", {0.0, 0.0, 0.30}, {20, 20, 20}}, {"frontal", {0.0, 0.0, 0.30}, {0, 0, 0}},
      {"tilted", {0.0, 0.0, 0.30}, {40, 0, 0}},      {"near", {0.0, 0.0, 0.15}, {0, 0, 0}},
      {"mid", {0.0, 0.0, 0.50}, {20, 20, 20}},       {"far", {0.0, 0.0, 1.00}, {20, 20, 20}},
      {"farthest", {0.0, 0.0, 2.00}, {20, 20, 20}},
  };
}

namespace {

std::vector<Step6> measure_steps(const Mouse6dSetup& setup, const filter::OneEuroPoseParams& p,
                                 std::vector<Record6>* records) {
  std::vector<Step6> steps;
  for (int axis = 0; axis < 3; ++axis) {
    StepSpec6 step;
    step.step_m = Eigen::Vector3d::Zero();
    step.step_m[axis] = 0.010;
    steps.push_back(measure_step6(setup, step, p, records));
  }
  return steps;
}

FilterTuning6 measure_tuning(const Mouse6dDynamicsReport& r, double pos_min, double pos_beta,
                             double rot_min, double rot_beta) {
  FilterTuning6 t;
  t.params.position.min_cutoff_hz = pos_min;
  t.params.position.beta = pos_beta;
  t.params.orientation.min_cutoff_hz = rot_min;
  t.params.orientation.beta = rot_beta;
  t.worst_step_settle_s = 0;
  for (const Step6& s : measure_steps(r.setup, t.params, nullptr))
    t.worst_step_settle_s =
        s.settle_frames < 0 ? kNaN : std::max(t.worst_step_settle_s, s.settle_s);
  const Jitter6 j = measure_jitter6(r.setup, default_jitter_cases().front(), r.jitter_frames,
                                    r.jitter_settle_frames, t.params);
  t.jitter_std_m = j.filtered.worst_position_std_m();
  t.jitter_std_deg = j.filtered.worst_angle_std_deg();
  t.lag_mean_m = measure_lag6(r.setup, r.lag_spec, t.params).added_m.mean;
  return t;
}

}  // namespace

Mouse6dDynamicsReport run_mouse6d_dynamics(const Mouse6dDynamicsOptions& o) {
  Mouse6dDynamicsReport r;
  r.setup.seed = o.seed;
  r.jitter_frames = o.quick ? 300 : 1500;
  r.jitter_settle_frames = o.quick ? 120 : 300;
  for (const StaticCase6& c : default_jitter_cases())
    r.jitter.push_back(
        measure_jitter6(r.setup, c, r.jitter_frames, r.jitter_settle_frames, r.filter, &r.records));
  for (double prediction_s : {0.0, 0.002, 1.0 / 60}) {
    filter::OneEuroPoseParams p = r.filter;
    p.prediction_s = prediction_s;
    r.lag.push_back(measure_lag6(r.setup, r.lag_spec, p, &r.records));
  }
  r.steps = measure_steps(r.setup, r.filter, &r.records);
  // The defaults against slower and faster tunings (position min_cutoff Hz, beta s/m;
  // orientation min_cutoff Hz, beta s/rad).
  const auto& dp = r.filter.position;
  const auto& dr = r.filter.orientation;
  r.tunings.push_back(measure_tuning(r, dp.min_cutoff_hz, dp.beta, dr.min_cutoff_hz, dr.beta));
  for (const std::array<double, 4>& t : {std::array<double, 4>{0.2, 300, 0.2, 15},
                                         {0.3, 600, 0.3, 30},
                                         {0.3, 150, 0.3, 8},
                                         {0.3, 50, 0.3, 3}})
    r.tunings.push_back(measure_tuning(r, t[0], t[1], t[2], t[3]));
  r.far_filter.position.beta = r.filter.position.beta / 10;
  r.far_filter.orientation.beta = r.filter.orientation.beta / 10;
  for (const Jitter6& j : r.jitter)
    if (j.pose.position_m.z() >= 1.0) {
      r.far_jitter_default.push_back(j);
      r.far_jitter_tuned.push_back(
          measure_jitter6(r.setup, j.pose, r.jitter_frames, r.jitter_settle_frames, r.far_filter));
    }
  r.far_lag_tuned = measure_lag6(r.setup, r.lag_spec, r.far_filter);
  r.resolution_frames_per_side = o.quick ? 8 : 20;
  r.resolution =
      measure_resolution6(r.setup, default_jitter_cases().front(), r.resolution_frames_per_side);
  r.resolution_far = measure_resolution6(r.setup, {"far", {0.0, 0.0, 1.0}, {20, 20, 20}},
                                         r.resolution_frames_per_side);
  r.range_frames = o.quick ? 6 : 30;
  const std::vector<double> near{0.25, 0.20, 0.18, 0.16, 0.15, 0.14, 0.13, 0.12, 0.11, 0.10};
  const std::vector<double> far{0.4, 0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 2.0, 2.5, 3.0, 3.5, 4.0};
  for (const std::array<double, 3> e : {std::array<double, 3>{20, 20, 20}, {0, 0, 0}})
    r.range_z.push_back(measure_range_z6(r.setup, e, 0.30, near, far, r.range_frames, &r.records));
  r.angle_frames = o.quick ? 4 : 10;
  for (int axis = 0; axis < 3; ++axis)
    r.angles.push_back(measure_angle_range6(r.setup, axis, 0.30, o.quick ? 10.0 : 5.0,
                                            axis == 2 ? 180.0 : 90.0, r.angle_frames, &r.records));
  device::Mouse6dProcessing low = device::default_mouse6d_processing();
  low.detect.threshold = static_cast<int>(r.low_threshold_dn);
  r.range_z_low_threshold = measure_range_z6(
      r.setup, {20, 20, 20}, 2.0, {}, {2.5, 3.0, 3.5, 4.0, 4.5, 5.0}, r.range_frames, nullptr, low);
  for (int axis = 0; axis < 2; ++axis)
    r.angles_low_threshold.push_back(measure_angle_range6(r.setup, axis, 0.30, o.quick ? 10.0 : 5.0,
                                                          90.0, r.angle_frames, nullptr, low));
  return r;
}

namespace {

// "83.3 / 83.3 / 100.0 ms", "not within the hold" for a step that never settles.
std::string step_times(const std::vector<Step6>& steps) {
  std::string out;
  for (const Step6& s : steps)
    out += (out.empty() ? "" : " / ") +
           (s.settle_frames < 0 ? std::string("not within the hold") : fmt(s.settle_s * 1e3, 1));
  return out + " ms";
}

// The title, how to reproduce it, the camera, device and processing.
void write_setup(const Mouse6dDynamicsReport& r, std::ostream& out, const std::string& command) {
  const auto& pos = r.filter.position;
  const auto& rot = r.filter.orientation;
  out << "# 6-DOF mouse: jitter, filter lag, resolution and range on rendered frames\n\n"
      << "Reproduce with `" << command << "`; raw data (one row per frame) in "
      << "`mouse6d-dynamics-raw.csv`.\n\n"
      << "Camera: 640x480, 37° FOV, lens k1 = " << r.setup.k1 << ", read noise σ "
      << r.setup.read_noise_dn
      << " DN, shot noise, PSF σ 0.6 px, 60 Hz. Device: the default pattern (3 mm LEDs, "
         "emission cos⁴). Processing: the tracker's vg::device::Mouse6dProcessor with its "
         "defaults (blobs over 25 DN, windowed centroid, identification on undistorted "
         "points, calibrated IPPE + LM given the true intrinsics and distortion), then the "
         "One Euro filter with its defaults (position "
      << pos.min_cutoff_hz << " Hz / beta " << pos.beta << " s/m, orientation " << rot.min_cutoff_hz
      << " Hz / beta " << rot.beta << " s/rad, d_cutoff " << pos.d_cutoff_hz << " Hz). Seed "
      << r.setup.seed << ".\n\n";
}

void write_summary(const Mouse6dDynamicsReport& r, std::ostream& out) {
  const Jitter6& ref = r.jitter.front();
  const Lag6& lag0 = r.lag.front();
  out << "## Summary beside the thesis\n\n"
      << "| | Thesis (Table 5.1) | ours |\n|---|---|---|\n"
      << "| Jitter, static at 30 cm (RX = RY = RZ = 20°), raw | 0.2 mm, 3° (1-3 Hz) | std ≤ "
      << mm(ref.raw.worst_position_std_m()) << " mm, ≤ " << fmt(ref.raw.worst_angle_std_deg(), 4)
      << "° (worst axis; peak-to-peak ≤ " << mm(worst_peak_to_peak(ref.raw, 0), 3) << " mm, ≤ "
      << fmt(worst_peak_to_peak(ref.raw, 3), 3) << "°) |\n"
      << "| same, One Euro filtered (target < 0.01 mm, < 0.01°) | | std ≤ "
      << mm(ref.filtered.worst_position_std_m()) << " mm, ≤ "
      << fmt(ref.filtered.worst_angle_std_deg(), 4) << "° (peak-to-peak ≤ "
      << mm(worst_peak_to_peak(ref.filtered, 0), 3) << " mm, ≤ "
      << fmt(worst_peak_to_peak(ref.filtered, 3), 3) << "°) |\n"
      << "| Lag the filter adds at 0.5 m/s (mean over the motion, from rest) | | "
      << mm(lag0.added_m.mean, 2) << " mm (last frame " << mm(lag0.added_end_m, 2) << " mm) |\n"
      << "| A 10 mm step of the device at rest, filtered within 0.1 mm after (X / Y / Z; "
         "target ≤ 150 ms) | | "
      << step_times(r.steps) << " |\n";
  for (const RangeZ6& z : r.range_z)
    out << "| Range Z on the axis, RX/RY/RZ " << fmt(z.euler_deg[0], 0) << "/"
        << fmt(z.euler_deg[1], 0) << "/" << fmt(z.euler_deg[2], 0) << "° | 14 cm - 1.0 m | "
        << interval(z.min_z_m, z.max_z_m, 100, 0, " cm") << " |\n";
  out << "| Range, orientation (each angle alone, 30 cm) | pitch ±180°, roll/heading ±45° | ";
  for (std::size_t i = 0; i < r.angles.size(); ++i)
    out << (i ? "; " : "") << axis_name(r.angles[i].axis) << " "
        << interval(r.angles[i].min_deg, r.angles[i].max_deg, 1, 0, "°");
  out << " |\n"
      << "| Resolution at 30 cm, X / Y / Z, RX / RY / RZ | | " << mm(r.resolution.step[0], 3)
      << " / " << mm(r.resolution.step[1], 3) << " / " << mm(r.resolution.step[2], 3) << " mm, "
      << fmt(r.resolution.step[3], 3) << " / " << fmt(r.resolution.step[4], 3) << " / "
      << fmt(r.resolution.step[5], 3) << "° |\n\n";
}

void write_steps(const Mouse6dDynamicsReport& r, std::ostream& out) {
  if (r.steps.empty()) return;
  const StepSpec6& s = r.steps.front().spec;
  out << "\n## Step response\n\n"
      << "At rest " << s.rest_frames << " frames at " << case_label(s.pose) << ", then moved by "
      << mm(s.step_m.norm(), 0) << " mm from one frame to the next and held " << s.hold_frames
      << " frames. Settling: from the first frame at the new place until the filtered position "
         "stays within "
      << mm(s.tolerance_m, 1)
      << " mm of where the raw poses put it (their mean over the second half of the hold), "
         "on the frames' 60 Hz capture stamps.\n\n"
      << "| step along | settled after | frames | filtered error, first frame | raw spread "
         "(worst) | lost |\n|---|---|---|---|---|---|\n";
  static constexpr const char* kAxes[] = {"X", "Y", "Z"};
  for (std::size_t i = 0; i < r.steps.size(); ++i) {
    const Step6& st = r.steps[i];
    out << "| " << (i < 3 ? kAxes[i] : "?") << " | "
        << (st.settle_frames < 0 ? "not within the hold" : fmt(st.settle_s * 1e3, 1) + " ms")
        << " | " << st.settle_frames << " | " << mm(st.first_error_m, 2) << " mm | "
        << mm(st.raw_worst_m, 3) << " mm | " << st.lost << " |\n";
  }
}

void write_tunings(const Mouse6dDynamicsReport& r, std::ostream& out) {
  if (r.tunings.empty()) return;
  out << "\nThe defaults against other tunings, each measured as above (the slowest of the three "
         "steps; the reference case's filtered jitter over "
      << r.jitter_frames << " frames; the lag the filter adds at 0.5 m/s, mean):\n\n"
      << "| position min_cutoff, beta / orientation | step settled | jitter std | lag at 0.5 "
         "m/s |\n|---|---|---|---|\n";
  for (std::size_t i = 0; i < r.tunings.size(); ++i) {
    const FilterTuning6& t = r.tunings[i];
    out << "| " << fmt(t.params.position.min_cutoff_hz, 1) << " Hz, "
        << fmt(t.params.position.beta, 0) << " s/m / " << fmt(t.params.orientation.min_cutoff_hz, 1)
        << " Hz, " << fmt(t.params.orientation.beta, 0) << " s/rad" << (i == 0 ? " (default)" : "")
        << " | "
        << (std::isfinite(t.worst_step_settle_s) ? fmt(t.worst_step_settle_s * 1e3, 1) + " ms"
                                                 : std::string("not within the hold"))
        << " | " << mm(t.jitter_std_m) << " mm, " << fmt(t.jitter_std_deg, 4) << "° | "
        << mm(t.lag_mean_m, 2) << " mm |\n";
  }
}

void write_jitter(const Mouse6dDynamicsReport& r, std::ostream& out) {
  out << "## Jitter of a static device\n\n"
      << r.jitter_frames << " frames (" << fmt(r.jitter_frames / 60.0, 0) << " s) after "
      << r.jitter_settle_frames
      << " frames of settling; std (peak-to-peak) of each output; position in mm, angles in "
         "degrees (Euler, R = Rx Ry Rz).\n\n"
      << "| case | | X | Y | Z | RX | RY | RZ | lost |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const Jitter6& j : r.jitter)
    for (int filtered = 0; filtered < 2; ++filtered) {
      const Spread6& s = filtered ? j.filtered : j.raw;
      out << "| " << (filtered ? "" : case_label(j.pose)) << " | "
          << (filtered ? "filtered" : "raw") << " |";
      for (int a = 0; a < 6; ++a) {
        const double scale = a < 3 ? 1e3 : 1.0;
        out << " " << fmt(s.axis[a].std * scale, 4) << " ("
            << fmt(s.axis[a].peak_to_peak * scale, 3) << ") |";
      }
      out << " " << (filtered ? "" : std::to_string(j.lost) + "/" + std::to_string(j.frames))
          << " |\n";
    }
}

void write_lag(const Mouse6dDynamicsReport& r, std::ostream& out) {
  const LagSpec6& ls = r.lag_spec;
  out << "\n## Lag in motion\n\n"
      << "At rest " << ls.rest_frames << " frames, then " << fmt(ls.velocity_mps.norm(), 2)
      << " m/s along X for " << ls.moving_frames << " frames ("
      << mm(ls.velocity_mps.norm() * ls.moving_frames / 60.0, 0)
      << " mm) at Z = " << fmt(ls.start_m.z() * 100, 0)
      << " cm, RX = RY = RZ = " << fmt(ls.euler_deg[0], 0)
      << "°. Along the motion, over the moving frames (mean / worst, mm; positive = behind the "
         "truth). The static jitter column is the worst-axis position std of the filtered "
         "output over the second half of the rest.\n\n"
      << "| prediction | filtered behind truth | raw behind truth | added by the filter | "
         "added, last frame | static jitter std | lost |\n|---|---|---|---|---|---|---|\n";
  for (const Lag6& l : r.lag)
    out << "| " << fmt(l.prediction_s * 1e3, 1) << " ms | " << mm(l.filtered_behind_m.mean, 2)
        << " / " << mm(l.filtered_behind_m.worst, 2) << " | " << mm(l.raw_behind_m.mean, 2) << " / "
        << mm(l.raw_behind_m.worst, 2) << " | " << mm(l.added_m.mean, 2) << " / "
        << mm(l.added_m.worst, 2) << " | " << mm(l.added_end_m, 2) << " | "
        << mm(l.static_jitter_std_m, 4) << " mm | " << l.lost << " |\n";
}

// The smoother tuning far away, when the report has far cases.
void write_far_filter(const Mouse6dDynamicsReport& r, std::ostream& out) {
  if (r.far_jitter_tuned.empty()) return;
  out << "\nFar away the raw noise is large enough to raise the filter's cutoff (its speed "
         "estimate is mostly noise): a smoother tuning, beta / 10 (position "
      << r.far_filter.position.beta << " s/m, orientation " << r.far_filter.orientation.beta
      << " s/rad), trades lag for jitter:\n\n"
      << "| case | Z std raw | default filter | beta / 10 | RX std raw | default | beta / 10 "
         "|\n|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < r.far_jitter_tuned.size(); ++i) {
    const Jitter6& d = r.far_jitter_default[i];
    const Jitter6& t = r.far_jitter_tuned[i];
    out << "| " << case_label(d.pose) << " | " << mm(d.raw.axis[2].std) << " mm | "
        << mm(d.filtered.axis[2].std) << " mm | " << mm(t.filtered.axis[2].std) << " mm | "
        << fmt(d.raw.axis[3].std, 4) << "° | " << fmt(d.filtered.axis[3].std, 4) << "° | "
        << fmt(t.filtered.axis[3].std, 4) << "° |\n";
  }
  out << "\nLag it adds at 0.5 m/s (as above): mean " << mm(r.far_lag_tuned.added_m.mean, 2)
      << " mm, worst " << mm(r.far_lag_tuned.added_m.worst, 2) << " mm, last frame "
      << mm(r.far_lag_tuned.added_end_m, 2) << " mm (default: " << mm(r.lag.front().added_m.mean, 2)
      << " / " << mm(r.lag.front().added_m.worst, 2) << " / " << mm(r.lag.front().added_end_m, 2)
      << " mm).\n";
}

void write_resolution(const Mouse6dDynamicsReport& r, std::ostream& out) {
  out << "\n## Resolution\n\n"
      << "Smallest step (tried 1 µm … 10 mm and 0.001° … 5°) after which all "
      << r.resolution_frames_per_side << " raw outputs lie beyond all "
      << r.resolution_frames_per_side
      << " before it (the frames after the step have their own "
         "noise):\n\n| case | X | Y | Z | RX | RY | RZ |\n|---|---|---|---|---|---|---|\n";
  for (const Resolution6* res : {&r.resolution, &r.resolution_far})
    out << "| " << case_label(res->pose) << " | " << mm(res->step[0], 3) << " mm | "
        << mm(res->step[1], 3) << " mm | " << mm(res->step[2], 3) << " mm | "
        << fmt(res->step[3], 3) << "° | " << fmt(res->step[4], 3) << "° | " << fmt(res->step[5], 3)
        << "° |\n";
}

void write_range_z(const Mouse6dDynamicsReport& r, std::ostream& out) {
  out << "\n## Range in Z\n\n"
      << "On the optical axis, " << r.range_frames
      << " frames per depth, swept from 30 cm down and up until the first depth that fails. "
         "Holds: every frame tracked and no false pose (position error > max(2 mm, 2 % Z) or "
         "orientation error > 5°). Errors: |position error| (3-D) and the rotation angle of "
         "the orientation error, worst (RMS); Z jitter std raw / filtered; of the LEDs in view, "
         "the faintest's total signal and the lowest brightest pixel (the detector's threshold "
         "is 25 DN).\n\n";
  for (const RangeZ6& z : r.range_z) {
    out << "### RX/RY/RZ = " << fmt(z.euler_deg[0], 0) << "/" << fmt(z.euler_deg[1], 0) << "/"
        << fmt(z.euler_deg[2], 0) << "°: " << interval(z.min_z_m, z.max_z_m, 100, 0, " cm")
        << "\n\nBelow: " << (z.below_min.empty() ? "not reached" : z.below_min)
        << ". Above: " << (z.above_max.empty() ? "not reached" : z.above_max) << ".\n\n"
        << "| Z | tracked | position error mm | angle error ° | Z jitter std raw / filtered mm "
           "| faintest LED: flux / peak DN | |\n|---|---|---|---|---|---|---|\n";
    for (const DepthPoint6& p : z.points) {
      const PoseCheck6& c = p.check;
      out << "| " << fmt(p.z_m * 100, 0) << " cm | " << c.tracked << "/" << c.frames << " | "
          << mm(c.position_m.worst, 3) << " (" << mm(c.position_m.rms, 3) << ") | "
          << fmt(c.angle_deg.worst, 3) << " (" << fmt(c.angle_deg.rms, 3) << ") | "
          << mm(c.z_raw.std, 4) << " / " << mm(c.z_filtered.std, 4) << " | "
          << fmt(c.min_led_flux_dn, 0) << " / " << fmt(c.min_led_peak_dn, 0) << " | "
          << (c.holds() ? "holds" : c.failure) << " |\n";
    }
    out << "\n";
  }
}

// The ranges with the detector's threshold lowered, when measured.
void write_low_threshold(const Mouse6dDynamicsReport& r, std::ostream& out) {
  if (r.angles_low_threshold.empty()) return;
  const RangeZ6& z = r.range_z_low_threshold;
  out << "\nWhat ends the far range and the tilt is the LEDs' brightness against the "
         "detector's threshold (25 DN). With it lowered to "
      << fmt(r.low_threshold_dn, 0) << " DN (ambient 6 DN, read noise 2 DN): Z at 20/20/20° "
      << interval(z.min_z_m, z.max_z_m, 100, 0, " cm")
      << " (swept from 2 m; beyond: " << (z.above_max.empty() ? "not reached" : z.above_max) << ")";
  for (const DepthPoint6& p : z.points)
    if (p.check.holds() && p.z_m > 2.0)
      out << "; at " << fmt(p.z_m * 100, 0) << " cm " << mm(p.check.position_m.worst, 1) << " mm, "
          << fmt(p.check.angle_deg.worst, 2) << "° worst";
  out << ".";
  for (const AngleRange6& a : r.angles_low_threshold)
    out << " " << axis_name(a.axis) << " " << interval(a.min_deg, a.max_deg, 1, 0, "°")
        << " (beyond: " << (a.above_max.empty() ? "not reached" : a.above_max) << ").";
  out << "\n";
}

void write_orientation_range(const Mouse6dDynamicsReport& r, std::ostream& out) {
  out << "## Orientation range\n\nEach Euler angle swept alone (the others 0) at 30 cm on the "
         "axis, "
      << r.angle_frames << " frames per angle, same rule as the Z range.\n\n"
      << "| angle | holds over | fails below because | fails above because |\n"
         "|---|---|---|---|\n";
  for (const AngleRange6& a : r.angles)
    out << "| " << axis_name(a.axis) << " | " << interval(a.min_deg, a.max_deg, 1, 0, "°") << " | "
        << (a.below_min.empty() ? "not reached" : a.below_min) << " | "
        << (a.above_max.empty() ? "not reached" : a.above_max) << " |\n";
  write_low_threshold(r, out);
  out << "\n| angle | value | position error mm | angle error ° | faintest LED: flux / peak DN "
         "| |\n|---|---|---|---|---|---|\n";
  for (const AngleRange6& a : r.angles)
    for (const auto& [angle, c] : a.points)
      out << "| " << axis_name(a.axis) << " | " << fmt(angle, 0) << "° | "
          << mm(c.position_m.worst, 3) << " | " << fmt(c.angle_deg.worst, 3) << " | "
          << fmt(c.min_led_flux_dn, 0) << " / " << fmt(c.min_led_peak_dn, 0) << " | "
          << (c.holds() ? "holds" : c.failure) << " |\n";
}

}  // namespace

void write_dynamics_markdown(const Mouse6dDynamicsReport& r, std::ostream& out,
                             const std::string& command) {
  if (r.jitter.empty() || r.lag.empty())
    throw std::invalid_argument("write_dynamics_markdown: the report has no jitter or lag run");
  write_setup(r, out, command);
  write_summary(r, out);
  write_jitter(r, out);
  write_lag(r, out);
  write_steps(r, out);
  write_tunings(r, out);
  write_far_filter(r, out);
  write_resolution(r, out);
  write_range_z(r, out);
  write_orientation_range(r, out);
}

}  // namespace vg::protocol
