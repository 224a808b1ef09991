#include "vg/protocol/laser_report.hpp"
#include "report_format.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <utility>

namespace vg::protocol {
namespace {

using report::fmt;

std::string worst_rms(const ErrorStats& e, int digits = 2) {
  if (e.count == 0) return "n/a";
  return "±" + fmt(e.worst, digits) + " (" + fmt(e.rms, digits) + ")";
}

// Widest off-axis angle up to which every row calibrated the screen and kept every cursor within
// `limit_px` (Euclidean, screen px).
double off_axis_limit(const std::vector<OffAxisRow>& rows, double limit_px) {
  double ok = kNaN;
  for (const auto& r : rows) {
    const auto& a = r.accuracy;
    if (!a.screen.found || a.missed > 0 || a.frames == 0 || a.dist.worst > limit_px) break;
    ok = r.off_axis_deg;
  }
  return ok;
}

}  // namespace

LaserReport run_laser_protocol(const LaserRunOptions& options) {
  LaserReport r;
  r.options = options;
  r.setup.seed = options.seed;
  const int fpp = options.quick ? 1 : options.frames_per_point;
  r.accuracy = measure_laser_accuracy(r.setup, fpp, &r.records);
  LaserSetup at30 = r.setup;
  at30.off_axis_deg = 30;
  r.accuracy_30 = measure_laser_accuracy(at30, fpp, &r.records);
  r.jitter = measure_laser_jitter(r.setup, options.quick ? 60 : options.jitter_frames, &r.records);
  LaserSetup roi = r.setup;
  roi.processing.roi.enabled = true;
  // Full and ROI alternately, so that both see the same load on a shared machine.
  const int rate_frames = options.quick ? 30 : options.rate_frames;
  const int rounds = options.quick ? 1 : 3;
  const int repeats = std::max(1, (options.quick ? 2 : options.rate_repeats) / rounds);
  double full_cpu = 0, roi_cpu = 0;
  for (int i = 0; i < rounds; ++i) {
    const LaserRate a = measure_laser_rate(r.setup, rate_frames, repeats);
    const LaserRate b = measure_laser_rate(roi, rate_frames, repeats);
    full_cpu += a.cpu_us_per_frame * a.frames, r.rate.frames += a.frames;
    roi_cpu += b.cpu_us_per_frame * b.frames, r.rate_roi.frames += b.frames;
    if (!std::isfinite(a.frames_per_s)) r.rate.frames_per_s = kNaN;
    if (!std::isfinite(b.frames_per_s)) r.rate_roi.frames_per_s = kNaN;
  }
  for (auto [rate, cpu] : {std::pair{&r.rate, full_cpu}, std::pair{&r.rate_roi, roi_cpu}}) {
    rate->cpu_us_per_frame = cpu / rate->frames;
    if (rate->frames_per_s == 0) rate->frames_per_s = 1e6 / rate->cpu_us_per_frame;
  }
  r.off_axis = measure_off_axis(r.setup, 70, 10);
  r.lens = measure_laser_lens(r.setup, {-0.2, 0.0, 0.0, 0.0});
  r.susceptibility = measure_laser_susceptibility(r.setup);
  r.room_changes = measure_room_changes(r.setup);
  LaserSetup fixed = r.setup;
  fixed.processing.follow_background = false;
  r.room_changes_fixed = measure_room_changes(fixed);
  return r;
}

namespace {

void write_setup(const LaserReport& r, std::ostream& out, const std::string& command) {
  const LaserSetup& s = r.setup;
  out << "# Laser pointer: measurement protocol on the synthetic camera (thesis Table 6.1)\n\n"
      << "Reproduce with `" << command << "`.\n\n"
      << "Camera: " << s.width << "x" << s.height << ", " << fmt(s.hfov_deg, 0)
      << "° FOV, read noise σ " << fmt(s.read_noise_dn, 0)
      << " DN, shot noise, PSF σ 0.6 px, ambient " << fmt(s.ambient_dn, 0)
      << " DN. Screen: " << fmt(s.screen_width_m, 2) << " x " << fmt(s.screen_height_m, 2)
      << " m showing " << s.processing.screen_width << "x" << s.processing.screen_height
      << " px (a checkerboard at 30 % contrast), its centre " << fmt(s.distance_m, 1)
      << " m from the camera, seen " << fmt(s.off_axis_deg, 0)
      << "° off its normal (thesis: camera and projector ~2 m away, optical axes 15° apart). "
         "Laser spot 4 px across in the camera, saturating. Processing: the tracker's own "
         "device::LaserProcessor (the first "
      << s.processing.calibration_frames
      << " frames white -> screen corners -> homography; then per frame the brightest small "
         "blob inside the screen above the spot threshold (at least "
      << s.processing.spot_threshold
      << " DN, raised with the screen's background level and noise) -> cursor). Errors are cursor "
         "- truth in screen pixels: worst "
         "|error| (RMS).\n\n";
}

void write_thesis_table(const LaserReport& r, std::ostream& out) {
  const LaserSetup& s = r.setup;
  out << "| | Thesis (Table 6.1) | ours, " << fmt(s.off_axis_deg, 0) << "° off-axis | ours, 30° "
      << "off-axis |\n|---|---|---|---|\n";
  out << "| X accuracy (25 points) | ±2 screen px average | " << worst_rms(r.accuracy.x) << " | "
      << worst_rms(r.accuracy_30.x) << " |\n";
  out << "| Y accuracy (25 points) | ±3 screen px average | " << worst_rms(r.accuracy.y) << " | "
      << worst_rms(r.accuracy_30.y) << " |\n";
  out << "| distance to the true spot | | " << worst_rms(r.accuracy.dist) << " | "
      << worst_rms(r.accuracy_30.dist) << " |\n";
  out << "| mean error (bias) X, Y | | " << fmt(r.accuracy.x.mean, 2) << ", "
      << fmt(r.accuracy.y.mean, 2) << " | " << fmt(r.accuracy_30.x.mean, 2) << ", "
      << fmt(r.accuracy_30.y.mean, 2) << " |\n";
  out << "| frames without a cursor | | " << r.accuracy.missed << "/" << r.accuracy.frames << " | "
      << r.accuracy_30.missed << "/" << r.accuracy_30.frames << " |\n";
  out << "| screen calibration, worst corner error (camera px) | | "
      << fmt(r.accuracy.screen.worst_px, 3) << " | " << fmt(r.accuracy_30.screen.worst_px, 3)
      << " |\n";
  out << "| jitter, static spot (std / peak-to-peak, screen px) | ±1 screen px | X "
      << fmt(r.jitter.x.std, 3) << " / " << fmt(r.jitter.x.peak_to_peak, 2) << ", Y "
      << fmt(r.jitter.y.std, 3) << " / " << fmt(r.jitter.y.peak_to_peak, 2) << " ("
      << r.jitter.frames << " frames, " << r.jitter.missed << " without cursor) | |\n";
  out << "| update rate, algorithm only (one core, CPU time) | 605 Hz | "
      << fmt(r.rate.frames_per_s, 0) << " Hz (" << fmt(r.rate.cpu_us_per_frame, 1)
      << " µs/frame, whole screen); ROI: " << fmt(r.rate_roi.frames_per_s, 0) << " Hz ("
      << fmt(r.rate_roi.cpu_us_per_frame, 1) << " µs/frame, "
      << fmt(r.rate_roi.cpu_us_per_frame / r.rate.cpu_us_per_frame, 2)
      << "x the whole screen's time in the same run) | |\n";
  out << "| update rate, overall | 60 Hz (camera) | camera-bound: the synthetic camera's 60 fps "
         "(vg-tracker --mode laser) | |\n";
  out << "| range | line of sight; works up to 30° off-axis | screen found and every cursor "
         "within 3 px up to "
      << fmt(off_axis_limit(r.off_axis, 3.0), 0) << "° off-axis (table below) | |\n\n";
}

void write_off_axis(const LaserReport& r, std::ostream& out) {
  out << "## Off-axis range (3 x 3 grid, 1 frame per point)\n\n"
      << "| off-axis | screen found | worst corner error (camera px) | worst |error| (screen "
         "px) | RMS | missed |\n|---|---|---|---|---|---|\n";
  for (const auto& row : r.off_axis) {
    const auto& a = row.accuracy;
    out << "| " << fmt(row.off_axis_deg, 0) << "° | " << (a.screen.found ? "yes" : "no") << " | "
        << fmt(a.screen.worst_px, 3) << " | " << (a.dist.count ? fmt(a.dist.worst, 2) : "n/a")
        << " | " << (a.dist.count ? fmt(a.dist.rms, 2) : "n/a") << " | " << a.missed << "/"
        << a.frames << " |\n";
  }
  out << "\nA wider angle compresses the far side of the screen into fewer camera pixels (the "
         "thesis: \"one pixel in the camera will map to several pixels on the screen\").\n\n";
}

void write_susceptibility(const LaserReport& r, std::ostream& out) {
  out << "## Susceptibility: ambient light and distractors (5 x 5 grid, 1 frame per point; then "
         "30 frames with the laser off)\n\n"
      << "| condition | screen found | worst |error| (screen px) | missed | false cursors "
         "(laser off) |\n|---|---|---|---|---|\n";
  for (const auto& row : r.susceptibility) {
    const auto& a = row.accuracy;
    out << "| " << row.condition << " | " << (a.screen.found ? "yes" : "no") << " | "
        << (a.dist.count ? fmt(a.dist.worst, 2) : "n/a") << " | " << a.missed << "/" << a.frames
        << " | " << row.false_cursors << "/" << row.laser_off_frames << " |\n";
  }
  out << "\nThe thesis: works in a dark and a normal indoor room; in direct sunlight the screen "
         "was not found (too little contrast).\n";
}

void write_room_changes(const LaserReport& r, std::ostream& out) {
  out << "\n## The room changes after calibration (calibrated in the light before; 10 grid "
         "points, the change, 30 frames with the laser off, then the 5 x 5 grid)\n\n"
      << "| change | worst |error| before / after (screen px) | missed after | false cursors "
         "(laser off) | washed-out frames | spot threshold before -> after (DN) | fixed "
         "threshold: false cursors, missed after |\n|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < r.room_changes.size(); ++i) {
    const auto& row = r.room_changes[i];
    const auto dist = [](const LaserAccuracy& a) {
      return a.dist.count ? fmt(a.dist.worst, 2) : std::string("n/a");
    };
    out << "| " << row.change.name << " | " << dist(row.before) << " / " << dist(row.after) << " | "
        << row.after.missed << "/" << row.after.frames << " | " << row.false_cursors << "/"
        << row.laser_off_frames << " | " << row.washed_out_frames << "/"
        << row.laser_off_frames + row.after.frames << " | " << row.threshold_before << " -> "
        << row.threshold_after << " |";
    if (i < r.room_changes_fixed.size())
      out << " " << r.room_changes_fixed[i].false_cursors << "/"
          << r.room_changes_fixed[i].laser_off_frames << ", "
          << r.room_changes_fixed[i].after.missed << "/" << r.room_changes_fixed[i].after.frames;
    out << " |\n";
  }
  out << "\nThe processor follows the screen's brightest background level per frame (a high "
         "quantile of ~1000 pixels on rows across the screen) and re-derives the spot threshold "
         "from "
         "it; when the threshold would pass the sensor's reach the screen is washed out and no "
         "cursor is given (never a guessed one). The last column is the threshold fixed at "
         "calibration.\n";
}

void write_lens(const LaserReport& r, std::ostream& out) {
  if (r.lens.empty()) return;
  out << "\n## The lens (" << fmt(r.setup.off_axis_deg, 0)
      << "° off-axis, plain white slide, 9 x 9 grid, 1 frame per point)\n\n"
      << "| lens | k1 from the sides | worst corner error (camera px) | mean distance (screen px) "
         "| worst | missed |\n|---|---|---|---|---|---|\n";
  for (const auto& row : r.lens) {
    const auto& a = row.accuracy;
    out << "| " << row.lens << " | "
        << (a.screen.plumb_k1 == 0.0 ? std::string("—") : fmt(a.screen.plumb_k1, 3))
        << (a.screen.lens_estimated ? " (used)" : "") << " | " << fmt(a.screen.worst_px, 3) << " | "
        << (a.dist.count ? fmt(a.dist.mean, 2) : "n/a") << " | "
        << (a.dist.count ? fmt(a.dist.worst, 2) : "n/a") << " | " << a.missed << "/" << a.frames
        << " |\n";
  }
  out << "\nWith a lens model (the camera file's, or k1 estimated from the screen's sides) the "
         "screen's outline and every spot are undistorted before the homography; without one "
         "the bent edges and spots cost pixels towards the screen's sides.\n\n";
}

}  // namespace

void write_laser_markdown(const LaserReport& r, std::ostream& out, const std::string& command) {
  write_setup(r, out, command);
  write_thesis_table(r, out);
  write_off_axis(r, out);
  write_lens(r, out);
  write_susceptibility(r, out);
  if (r.room_changes.empty()) return;
  write_room_changes(r, out);
}

void write_laser_csv(const LaserRecords& records, std::ostream& out) {
  out << "measure,setup,frame,laser_on,true_x_px,true_y_px,cursor,cursor_x_px,cursor_y_px\n";
  out << std::setprecision(6) << std::fixed;
  for (const auto& r : records) {
    out << r.measure << ",\"" << r.setup << "\"," << r.frame << "," << r.laser_on << ",";
    if (r.laser_on)
      out << r.true_px.x << "," << r.true_px.y;
    else
      out << ",";
    out << "," << r.cursor << ",";
    if (r.cursor)
      out << r.cursor_px.x << "," << r.cursor_px.y;
    else
      out << ",";
    out << "\n";
  }
}

}  // namespace vg::protocol
