#include <ostream>
#include <string>
#include <vector>

#include "report_format.hpp"
#include "vg/protocol/robustness.hpp"

namespace vg::protocol {

namespace {

using report::fmt;

constexpr double kStopsBelow = 0.9;  // "stops tracking": tracked on fewer frames than this

void write_setup(int frames, std::ostream& os, const std::string& command) {
  const double v6 = synth::lissajous_peak_speed(robustness_motion(RobustDevice::Mouse6d), 60.0);
  const double v4 = synth::lissajous_peak_speed(robustness_motion(RobustDevice::Mouse4d), 60.0);
  os << "# Robustness to camera effects\n\n"
     << "Reproduce with `" << command << "`.\n\n"
     << "The devices moved by hand (one " << kRobustCycleFrames
     << "-frame Lissajous cycle at 60 fps, " << frames
     << " frames of it spread evenly): the 6-DOF pattern around 35 cm (peak " << fmt(v6, 2)
     << " m/s), the 4-DOF pair around 1 m (peak " << fmt(v4, 2)
     << " m/s); the thesis camera, k1 = -0.2, calibrated; read noise 2 DN; the tracker's "
        "processing without filter. One camera effect per row (docs/synth.md \"Camera "
        "effects\"; the flags are vg-synth's). Error: the position against the truth's "
        "(mid-exposure, middle row) over the tracked frames; wrong: tracked more than "
     << fmt(kRobustWrongMm, 0)
     << " mm off; false blobs: blobs after the fragment rule farther than an LED's radius + 3 px "
        "from every lit LED, per frame.\n\n";
}

void write_rows(const std::vector<RobustnessRow>& rows, std::ostream& os) {
  os << "| device | effect | strength | setting | tracked | median mm | worst mm | wrong | "
        "false blobs / frame |\n"
     << "|---|---|---|---|---|---|---|---|---|\n";
  for (const RobustnessRow& r : rows)
    os << "| " << r.device << " | " << r.effect << " | " << r.strength << " | "
       << (r.flags.empty() ? "" : "`" + r.flags + "`") << " | "
       << fmt(100.0 * r.tracked_fraction(), 1) << " % | " << fmt(r.median_mm, 2) << " | "
       << fmt(r.worst_mm, 2) << " | " << r.wrong << " | " << fmt(r.false_blobs_per_frame, 1)
       << " |\n";
}

// Per device, the mildest strength of each effect that tracks fewer than kStopsBelow of the
// frames, or that it tracks at every strength tried.
void write_limits(const std::vector<RobustnessRow>& rows, std::ostream& os) {
  os << "\nWhere each device stops tracking (tracked below " << fmt(100 * kStopsBelow, 0)
     << " % of the frames):\n\n";
  std::string device, effect;
  bool reported = true;
  auto close = [&]() {
    if (!reported) os << "- " << device << ", " << effect << ": tracks at every strength tried\n";
  };
  for (const RobustnessRow& r : rows) {
    if (r.strength == "none") continue;
    if (r.device != device || r.effect != effect) {
      close();
      device = r.device, effect = r.effect, reported = false;
    }
    if (!reported && r.tracked_fraction() < kStopsBelow) {
      os << "- " << device << ", " << effect << ": at " << r.strength << " (`" << r.flags << "`), "
         << fmt(100.0 * r.tracked_fraction(), 1) << " % tracked\n";
      reported = true;
    }
  }
  close();
}

}  // namespace

void write_robustness_markdown(const std::vector<RobustnessRow>& rows, int frames, std::ostream& os,
                               const std::string& command) {
  write_setup(frames, os, command);
  write_rows(rows, os);
  write_limits(rows, os);
}

void write_robustness_csv(const std::vector<RobustnessRow>& rows, std::ostream& os) {
  os << "device,effect,strength,setting,frames,tracked,median_mm,worst_mm,wrong,"
        "false_blobs_per_frame,blobs_dropped\n";
  for (const RobustnessRow& r : rows)
    os << r.device << ',' << r.effect << ',' << r.strength << ",\"" << r.flags << "\"," << r.frames
       << ',' << r.tracked << ',' << r.median_mm << ',' << r.worst_mm << ',' << r.wrong << ','
       << r.false_blobs_per_frame << ',' << r.blobs_dropped << '\n';
}

}  // namespace vg::protocol
