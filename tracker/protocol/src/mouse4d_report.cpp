#include "vg/protocol/mouse4d_report.hpp"
#include "report_format.hpp"

#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>

#include "vg/camera/camera_model.hpp"

namespace vg::protocol {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

using report::fmt;

std::string mm(double m, int digits = 3) { return fmt(m * 1e3, digits); }

std::string worst_rms_mm(const ErrorStats& e) {
  return "±" + mm(e.worst) + " (RMS " + mm(e.rms) + ")";
}

std::string worst_rms_deg(const ErrorStats& e) {
  return "±" + fmt(e.worst, 3) + "° (RMS " + fmt(e.rms, 3) + "°)";
}

// Worst roll error over a full turn for a device with B marked (brighter), calibrated lens.
double marked_roll_sweep(std::uint64_t seed) {
  Mouse4dSetup s;
  s.seed = seed;
  s.processing.device.marked = pose4::MarkedLed::B;
  s.processing.device.cue = pose4::MarkCue::Area;  // its peak saturates: compare areas
  // The synthetic marked LED is 1.6x brighter and 1.4x larger: allow that much difference.
  s.processing.rules.max_peak_ratio = 3;
  s.processing.rules.max_area_ratio = 4;
  synth::GridSpec g = accuracy_grid({1.0}, 0.0, 1);
  double worst = 0;
  for (int deg = -175; deg <= 180; deg += 15) {
    g.rz_deg = deg;
    g.points = 1;
    const Accuracy4 a = measure_accuracy(s, g);
    if (a.lost > 0) return kNaN;
    worst = std::max(worst, a.roll.worst);
  }
  return worst;
}

}  // namespace

std::vector<Mouse4dSetup> report_setups(std::uint64_t seed) {
  std::vector<Mouse4dSetup> v;
  for (auto [lens, model] : {std::pair{Lens::Distorted, Pose4ModelKind::Calibrated},
                             std::pair{Lens::Distorted, Pose4ModelKind::Thesis},
                             std::pair{Lens::Ideal, Pose4ModelKind::Thesis},
                             std::pair{Lens::Ideal, Pose4ModelKind::Calibrated}}) {
    Mouse4dSetup s;
    s.lens = lens;
    s.model = model;
    s.seed = seed;
    v.push_back(s);
  }
  return v;
}

Mouse4dReport run_mouse4d_protocol(const Mouse4dRunOptions& options) {
  Mouse4dReport rep;
  rep.options = options;
  const int fpp = options.quick ? 1 : options.frames_per_point;
  const int jitter = options.quick ? 60 : options.jitter_frames;
  const int res = options.quick ? 8 : options.resolution_frames;
  const int rate = options.quick ? 40 : options.rate_frames;
  std::vector<double> yaws;
  for (int d = 0; d <= 60; d += 5) yaws.push_back(d * kDeg);
  for (const Mouse4dSetup& setup : report_setups(options.seed)) {
    Mouse4dSetupResult r;
    r.setup = setup;
    for (double z : options.depths_m) {
      r.per_depth.push_back(measure_accuracy(setup, accuracy_grid({z}, 0.0, fpp), &rep.records));
    }
    for (const Accuracy4& a : r.per_depth) {
      for (auto [all, one] :
           {std::pair{&r.all_depths.x, &a.x}, std::pair{&r.all_depths.y, &a.y},
            std::pair{&r.all_depths.z, &a.z}, std::pair{&r.all_depths.roll, &a.roll},
            std::pair{&r.all_depths.z_centred, &a.z_centred},
            std::pair{&r.all_depths.z_off_centre, &a.z_off_centre}})
        all->merge(*one);
      r.all_depths.frames += a.frames;
      r.all_depths.lost += a.lost;
    }
    r.orientation = measure_accuracy(
        setup, accuracy_grid(options.depths_m, options.orientation_deg, fpp), &rep.records);
    r.jitter = measure_jitter(setup, {0, 0, 1.0}, jitter, &rep.records);
    r.resolution = measure_resolution(setup, {0, 0, 1.0}, res);
    r.range = measure_range(setup);
    Mouse4dSetup roi = setup;
    r.rate_full = measure_rate(setup, rate);
    roi.processing.roi_tracking = true;
    r.rate_roi = measure_rate(roi, rate);
    r.susceptibility = measure_susceptibility(setup);
    const synth::Scene scene = mouse4d_scene(setup, synth::Motion{});
    r.tilt = pose4::tilt_error_curve(*make_model(setup), scene.camera,
                                     setup.processing.device.baseline_m, {0, 0, 1.0}, yaws);
    rep.setups.push_back(std::move(r));
  }
  rep.roll_range_marked_worst_deg = marked_roll_sweep(options.seed);
  return rep;
}

namespace {

// One row of the table against the thesis: a cell per setup.
struct ThesisRow {
  std::ostream& out;
  const Mouse4dReport& rep;
  template <class Cell>
  void operator()(const std::string& name, const std::string& thesis, Cell cell) const {
    out << "| " << name << " | " << thesis << " |";
    for (const auto& s : rep.setups) out << " " << cell(s) << " |";
    out << "\n";
  }
};

void write_setup(const Mouse4dReport& rep, std::ostream& out, const std::string& command) {
  const auto& o = rep.options;
  std::ostringstream depths;
  for (std::size_t i = 0; i < o.depths_m.size(); ++i)
    depths << (i ? ", " : "") << fmt(o.depths_m[i], 2) << " m";
  out << "# 4-DOF mouse: measurement protocol on the synthetic camera\n\n"
      << "Reproduce with `" << command << "`.\n\n"
      << "Camera: 640x480, 37° horizontal FOV, principal point at the centre, read noise σ 2 DN, "
         "shot noise (4 e-/DN), lens PSF σ 0.6 px, ambient 6 DN; distorted lens k1 = -0.2. "
         "Device: two 3 mm LEDs 100 mm apart (vg::synth::mouse4d_device). Processing: "
         "vg::detect blob detector (threshold 25) + windowed centroid + vg::pose4. The "
         "calibrated model gets the renderer's true intrinsics and distortion; the thesis model "
         "only the 37° FOV (eq. 4.1.1-4.1.3).\n\n"
      << "Accuracy: 5 x 5 positions over ±0.20 m x ±0.15 m on planes at " << depths.str() << ", "
      << (o.quick ? 1 : o.frames_per_point)
      << " frame(s) per position, worst |error| (the thesis's figure) and RMS. "
         "Orientation: the same grid with roll set to "
      << fmt(o.orientation_deg, 0) << "°.\n\n";
}

void write_accuracy_rows(const Mouse4dReport& rep, const ThesisRow& row) {
  const auto& o = rep.options;
  std::size_t one_m = 0;
  for (std::size_t i = 0; i < o.depths_m.size(); ++i)
    if (std::abs(o.depths_m[i] - 1.0) < 1e-9) one_m = i;
  row("X accuracy at 1 m (mm)", "±1 mm",
      [&](const auto& s) { return worst_rms_mm(s.per_depth[one_m].x); });
  row("Y accuracy at 1 m (mm)", "±1 mm",
      [&](const auto& s) { return worst_rms_mm(s.per_depth[one_m].y); });
  row("Z accuracy at 1 m, centred (mm)", "±3 mm",
      [&](const auto& s) { return worst_rms_mm(s.per_depth[one_m].z_centred); });
  row("Z accuracy at 1 m, off-centre (mm)", "±5 mm",
      [&](const auto& s) { return worst_rms_mm(s.per_depth[one_m].z_off_centre); });
  row("X / Y / Z accuracy, all depths (mm)", "", [&](const auto& s) {
    return "±" + mm(s.all_depths.x.worst) + " / ±" + mm(s.all_depths.y.worst) + " / ±" +
           mm(s.all_depths.z.worst);
  });
  row("Roll accuracy (set " + fmt(o.orientation_deg, 0) + "°)", "±2° at 1 m",
      [&](const auto& s) { return worst_rms_deg(s.orientation.roll); });
}

void write_jitter_rate_range_rows(const ThesisRow& row) {
  row("Jitter X / Y / Z, std (mm)", "not noticeable", [&](const auto& s) {
    return mm(s.jitter.x.std) + " / " + mm(s.jitter.y.std) + " / " + mm(s.jitter.z.std);
  });
  row("Jitter X / Y / Z, peak-to-peak (mm)", "", [&](const auto& s) {
    return mm(s.jitter.x.peak_to_peak) + " / " + mm(s.jitter.y.peak_to_peak) + " / " +
           mm(s.jitter.z.peak_to_peak);
  });
  row("Jitter roll std / p-p (deg)", "", [&](const auto& s) {
    return fmt(s.jitter.roll.std, 4) + " / " + fmt(s.jitter.roll.peak_to_peak, 4);
  });
  row("Resolution X / Y / Z (mm), roll (deg)", "tied to pixel precision (3.4)", [&](const auto& s) {
    return mm(s.resolution.x_m, 2) + " / " + mm(s.resolution.y_m, 2) + " / " +
           mm(s.resolution.z_m, 2) + ", " + fmt(s.resolution.roll_deg, 3);
  });
  row("Update rate, algorithm only, full frame", "20 Hz ± 2",
      [&](const auto& s) { return fmt(s.rate_full.frames_per_s, 0) + " frames/s"; });
  row("Update rate, algorithm only, ROI tracking", "",
      [&](const auto& s) { return fmt(s.rate_roi.frames_per_s, 0) + " frames/s"; });
  row("Range Z, baseline horizontal", "13.5 cm - 1.5 m", [&](const auto& s) {
    return mm(s.range.min_z_m, 0) + " mm - " + fmt(s.range.max_z_m, 1) + " m";
  });
  row("Range Z, baseline diagonal (min)", "",
      [&](const auto& s) { return mm(s.range.min_z_diagonal_m, 0) + " mm"; });
  row("Z error at 10° / 20° / 30° yaw (tilt, mm)", "assumes no tilt", [&](const auto& s) {
    return mm(s.tilt[2].position_error_m[2], 1) + " / " + mm(s.tilt[4].position_error_m[2], 1) +
           " / " + mm(s.tilt[6].position_error_m[2], 1);
  });
}

void write_thesis_table(const Mouse4dReport& rep, std::ostream& out) {
  out << "## Against the thesis (Table 4.1)\n\n| Parameter | Thesis (Table 4.1) |";
  for (const auto& s : rep.setups) out << " " << s.setup.label() << " |";
  out << "\n|---|---|";
  for (std::size_t i = 0; i < rep.setups.size(); ++i) out << "---|";
  out << "\n";
  const ThesisRow row{out, rep};
  write_accuracy_rows(rep, row);
  write_jitter_rate_range_rows(row);
  out << "\nRange (orientation): identical LEDs give roll in (-90°, 90°] (thesis: ±90° with a B&W "
         "camera); with B marked (the synthetic marked LED is brighter and larger; compared by "
         "spot area, since its peak saturates) the full turn is tracked, worst roll error over a "
         "360° sweep in 15° steps at 1 m: "
      << fmt(rep.roll_range_marked_worst_deg, 3) << "° (thesis: ±180° with a colour camera).\n\n";
  out << "Range: the Z interval over which every frame tracks with |Z error| <= max(2 mm, 1 % Z); "
         "at 13.5 cm the 100 mm baseline only fits the 37° view along the image diagonal.\n\n";
}

void write_accuracy_per_depth(const Mouse4dReport& rep, std::ostream& out) {
  const auto& o = rep.options;
  out << "## Accuracy per depth\n\n| Setup | Z (m) | X worst / RMS (mm) | Y worst / RMS (mm) | "
         "Z worst / RMS / mean (mm) | roll worst (deg) | lost |\n|---|---|---|---|---|---|---|\n";
  for (const auto& s : rep.setups)
    for (std::size_t i = 0; i < o.depths_m.size(); ++i) {
      const Accuracy4& a = s.per_depth[i];
      out << "| " << s.setup.label() << " | " << fmt(o.depths_m[i], 2) << " | " << mm(a.x.worst)
          << " / " << mm(a.x.rms) << " | " << mm(a.y.worst) << " / " << mm(a.y.rms) << " | "
          << mm(a.z.worst) << " / " << mm(a.z.rms) << " / " << mm(a.z.mean) << " | "
          << fmt(a.roll.worst, 3) << " | " << a.lost << "/" << a.frames << " |\n";
    }
}

void write_susceptibility(const Mouse4dReport& rep, std::ostream& out) {
  out << "\n## Susceptibility to the environment (grid at 1 m, adaptive threshold)\n\n"
         "| Setup | Condition | tracked | false poses (> 5 mm) | worst error (mm) |\n"
         "|---|---|---|---|---|\n";
  for (const auto& s : rep.setups) {
    if (s.setup.model != Pose4ModelKind::Calibrated || s.setup.lens != Lens::Distorted) continue;
    for (const Susceptibility& c : s.susceptibility)
      out << "| " << s.setup.label() << " | " << c.condition << " | " << c.tracked << "/"
          << c.frames << " | " << c.wrong << " | " << mm(c.worst_error_m) << " |\n";
  }
  out << "\nA light that looks like an LED makes the pair ambiguous: the frame is reported lost "
         "(never a guessed pose).\n";
}

void write_tilt(const Mouse4dReport& rep, std::ostream& out) {
  out << "\n## Tilt: error against yaw about the device's y axis (noise-free, at (0, 0, 1 m))\n\n"
         "| yaw (deg) |";
  for (const auto& s : rep.setups) out << " " << s.setup.label() << ": dZ / dX (mm) |";
  out << "\n|---|";
  for (std::size_t i = 0; i < rep.setups.size(); ++i) out << "---|";
  out << "\n";
  for (std::size_t k = 0; k < rep.setups.front().tilt.size(); ++k) {
    out << "| " << fmt(rep.setups.front().tilt[k].yaw_rad / kDeg, 0) << " |";
    for (const auto& s : rep.setups)
      out << " " << mm(s.tilt[k].position_error_m[2], 1) << " / "
          << mm(s.tilt[k].position_error_m[0], 2) << " |";
    out << "\n";
  }
  out << "\nThe foreshortened baseline makes Z too large by about Z (1/cos(yaw) - 1); pitch "
         "about the baseline itself changes nothing.\n";
}

}  // namespace

void write_markdown(const Mouse4dReport& rep, std::ostream& out, const std::string& command) {
  write_setup(rep, out, command);
  write_thesis_table(rep, out);
  write_accuracy_per_depth(rep, out);
  write_susceptibility(rep, out);
  write_tilt(rep, out);
}

void write_csv(const Records& records, std::ostream& out) {
  out << "measure,setup,frame,true_x_m,true_y_m,true_z_m,true_roll_deg,state,x_m,y_m,z_m,roll_"
         "deg\n";
  out << std::setprecision(9);
  for (const FrameRecord& r : records) {
    out << r.measure << ",\"" << r.setup << "\"," << r.frame << "," << r.true_position_m[0] << ","
        << r.true_position_m[1] << "," << r.true_position_m[2] << "," << r.true_roll_deg << ","
        << (r.tracking ? "tracking" : "lost");
    if (r.tracking)
      out << "," << r.position_m[0] << "," << r.position_m[1] << "," << r.position_m[2] << ","
          << r.roll_deg;
    else
      out << ",,,,";
    out << "\n";
  }
}

}  // namespace vg::protocol
