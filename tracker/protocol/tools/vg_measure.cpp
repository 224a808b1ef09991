// vg-measure: the measurement protocol (docs/design.md 7) and the camera FOV measurement (thesis
// 4.5.3).
//   vg-measure mouse4d --out DIR [--quick]          Markdown report + raw CSV
//   vg-measure mouse6d --out DIR                    Table 5.1 (calibrated, auto-calibrated),
//                                                   Figure 5.3 (SVG), trigger
//   vg-measure mouse6d-dynamics --out DIR [--quick] 6-DOF jitter, lag, resolution, range
//   vg-measure laser --out DIR [--quick]            Table 6.1 (laser pointer): report + CSV
//   vg-measure robustness --out DIR [--quick]       both mice under each camera effect
//   vg-measure fov --sample D:PX ... | --csv FILE | --image D=PATH ... | --synthetic
//   vg-measure tilt [--z 1.0]                       error of the 4-DOF pose against yaw
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "vg/camera/camera_model.hpp"
#include "vg/cli/output_paths.hpp"
#include "vg/cli/parse.hpp"
#include "vg/detect/blob_detector.hpp"
#include "vg/device/mouse4d_processor.hpp"
#include "vg/io/grey.hpp"
#include "vg/io/source_error.hpp"
#include "vg/pose4/fov.hpp"
#include "vg/pose4/pinhole_model.hpp"
#include "vg/pose4/thesis_model.hpp"
#include "vg/pose4/tilt.hpp"
#include "vg/protocol/laser_report.hpp"
#include "vg/protocol/mouse4d_report.hpp"
#include "vg/protocol/mouse6d_dynamics_report.hpp"
#include "vg/protocol/mouse6d_protocol.hpp"
#include "vg/protocol/robustness.hpp"

namespace {

constexpr double kDeg = std::numbers::pi / 180;

// An output the command line refuses (exit 2): it exists without --overwrite, or cannot be
// written.
class OutputRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The two files a report subcommand writes into --out, opened before the (long) run: an
// existing one needs --overwrite.
struct ReportOutputs {
  std::filesystem::path report, data;
  std::ofstream report_out, data_out;
};

ReportOutputs open_outputs(const std::string& out_dir, const char* report, const char* data,
                           bool overwrite) {
  ReportOutputs o{
      std::filesystem::path(out_dir) / report, std::filesystem::path(out_dir) / data, {}, {}};
  vg::cli::OutputPaths paths(overwrite);
  paths.add_output_file("--out", o.report);
  paths.add_output_file("--out", o.data);
  try {
    paths.check();
  } catch (const vg::cli::OutputPathError& e) {
    throw OutputRefused(e.what());
  }
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  for (const auto* file : {&o.report, &o.data})
    if (const auto why = vg::cli::unwritable_reason(*file))
      throw OutputRefused("--out " + file->string() + ": " + *why);
  o.report_out.open(o.report);
  o.data_out.open(o.data);
  if (!o.report_out || !o.data_out) throw OutputRefused("--out " + out_dir + ": cannot write");
  return o;
}

std::string command_line(int argc, char** argv) {
  std::string s = "vg-measure";
  for (int i = 1; i < argc; ++i) s += std::string(" ") + argv[i];
  return s;
}

// Baseline in pixels of the two LEDs in an image (thesis model: only the pixel distance).
double baseline_from_image(const std::string& path) {
  cv::Mat im;
  try {
    im = vg::io::read_grey8(path);  // the image-sequence source's checks and decode
  } catch (const vg::io::SourceError& e) {
    throw std::runtime_error("cannot read image " + path + ": " + e.what());
  }
  vg::device::Mouse4dProcessing p = vg::protocol::protocol_mouse4d_processing();
  p.adaptive_threshold = true;
  p.rules.min_depth_m = 1e-3;
  p.rules.max_depth_m = 1e3;
  auto model = std::make_shared<vg::pose4::ThesisModel>(im.cols, im.rows, 37 * kDeg, 0.1);
  vg::device::Mouse4dProcessor proc(model, p);
  const auto r = proc.process(im);
  if (!r.tracking())
    throw std::runtime_error(path + ": the two LEDs were not found (" +
                             std::string(vg::pose4::to_string(r.reason)) + ")");
  return r.quality.baseline_px;
}

// A number of an input (`where` names it); std::stod alone says only "stod".
double number(const std::string& text, const std::string& where) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(v))
    throw std::runtime_error(where + ": '" + text + "' is not a number");
  return v;
}

int run_fov(const std::vector<std::string>& samples, const std::string& csv,
            const std::vector<std::string>& images, bool synthetic, int width, double baseline,
            bool through_origin) {
  std::vector<vg::pose4::FovSample> s;
  for (const std::string& t : samples) {
    const auto colon = t.find(':');
    if (colon == std::string::npos) throw std::runtime_error("--sample wants D:PX, got " + t);
    s.push_back({number(t.substr(0, colon), "--sample " + t),
                 number(t.substr(colon + 1), "--sample " + t)});
  }
  if (!csv.empty()) {
    std::ifstream in(csv);
    if (!in) throw std::runtime_error("cannot read " + csv);
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
      ++n;
      if (line.empty() || line[0] == '#' || std::isalpha(static_cast<unsigned char>(line[0])))
        continue;
      std::vector<double> v;
      std::stringstream ls(line);
      for (std::string cell; std::getline(ls, cell, ',');)
        v.push_back(number(cell, csv + ":" + std::to_string(n)));
      if (v.size() == 2)
        s.push_back({v[0], v[1]});
      else if (v.size() == 5)
        s.push_back({v[0], std::hypot(v[3] - v[1], v[4] - v[2])});
      else
        throw std::runtime_error(csv + ":" + std::to_string(n) +
                                 ": want distance_m,baseline_px or distance_m,ua,va,ub,vb");
    }
  }
  for (const std::string& t : images) {
    const auto eq = t.find('=');
    if (eq == std::string::npos) throw std::runtime_error("--image wants D=PATH, got " + t);
    s.push_back({number(t.substr(0, eq), "--image " + t), baseline_from_image(t.substr(eq + 1))});
  }
  if (synthetic) {
    // The device straight ahead at known distances on the thesis camera (37 degrees).
    vg::protocol::Mouse4dSetup setup;
    setup.lens = vg::protocol::Lens::Ideal;
    for (double d : {0.4, 0.6, 0.8, 1.0, 1.2, 1.5}) {
      const vg::synth::SyntheticCamera cam(vg::protocol::mouse4d_scene(
          setup, vg::synth::static_motion(vg::synth::Pose::from_euler(0, 0, 0, {0, 0, d}), 1)));
      vg::device::Mouse4dProcessor proc(vg::protocol::make_model(setup), setup.processing);
      const auto r = proc.process(cam.render(0).image);
      if (!r.tracking())
        throw std::runtime_error("synthetic frame at " + std::to_string(d) + " m lost");
      s.push_back({d, r.quality.baseline_px});
    }
    std::cout << "synthetic camera: 640x480, true horizontal FOV 37.000 deg\n";
  }
  const auto e = through_origin ? vg::pose4::estimate_fov_through_origin(s, width, baseline)
                                : vg::pose4::estimate_fov(s, width, baseline);
  std::cout << "samples: " << e.samples << "\n"
            << "horizontal FOV: " << e.hfov_rad / kDeg << " deg\n"
            << "distance offset d0: " << e.distance_offset_m << " m (add to measured distances)\n"
            << "RMS misfit of the image width: " << e.rms_residual_m * 1e3 << " mm\n";
  return 0;
}

int run_tilt(double z) {
  const auto ideal = vg::camera::from_fov(640, 480, 37 * kDeg);
  const vg::pose4::PinholeModel model(ideal, 0.1);
  std::vector<double> yaws;
  for (int d = 0; d <= 60; d += 5) yaws.push_back(d * kDeg);
  std::cout << "yaw_deg,z_error_mm,x_error_mm,z_error_first_order_mm\n";
  for (const auto& e : vg::pose4::tilt_error_curve(model, ideal, 0.1, {0, 0, z}, yaws))
    std::cout << e.yaw_rad / kDeg << "," << e.position_error_m[2] * 1e3 << ","
              << e.position_error_m[0] * 1e3 << "," << z * (1 / std::cos(e.yaw_rad) - 1) * 1e3
              << "\n";
  return 0;
}

int run_mouse4d(const std::string& out_dir, bool overwrite, bool quick, int frames_per_point,
                std::uint64_t seed, const std::string& command) {
  ReportOutputs out = open_outputs(out_dir, "mouse4d-report.md", "mouse4d-raw.csv", overwrite);
  vg::protocol::Mouse4dRunOptions o;
  o.quick = quick;
  o.frames_per_point = frames_per_point;
  o.seed = seed;
  const auto report = vg::protocol::run_mouse4d_protocol(o);
  vg::protocol::write_markdown(report, out.report_out, command);
  vg::protocol::write_csv(report.records, out.data_out);
  std::cout << "wrote " << out.report.string() << " and " << out.data.string() << " ("
            << report.records.size() << " frames)\n";
  return 0;
}

int run_laser(const std::string& out_dir, bool overwrite, bool quick, std::uint64_t seed,
              const std::string& command) {
  ReportOutputs out = open_outputs(out_dir, "laser-report.md", "laser-raw.csv", overwrite);
  vg::protocol::LaserRunOptions o;
  o.quick = quick;
  o.seed = seed;
  const auto report = vg::protocol::run_laser_protocol(o);
  vg::protocol::write_laser_markdown(report, out.report_out, command);
  vg::protocol::write_laser_csv(report.records, out.data_out);
  std::cout << "wrote " << out.report.string() << " and " << out.data.string() << " ("
            << report.records.size() << " frames)\n";
  return 0;
}

int run_mouse6d(const std::string& out_dir, bool overwrite, int frames_per_point,
                std::uint64_t seed, const std::string& command) {
  ReportOutputs out =
      open_outputs(out_dir, "mouse6d-report.md", "mouse6d-error-along-x.svg", overwrite);
  vg::protocol::write_mouse6d_report({frames_per_point, seed}, out.report_out, out.data_out,
                                     command);
  std::cout << "wrote " << out.report.string() << " and " << out.data.string() << "\n";
  return 0;
}

int run_mouse6d_dynamics(const std::string& out_dir, bool overwrite, bool quick, std::uint64_t seed,
                         const std::string& command) {
  ReportOutputs out =
      open_outputs(out_dir, "mouse6d-dynamics-report.md", "mouse6d-dynamics-raw.csv", overwrite);
  vg::protocol::Mouse6dDynamicsOptions o;
  o.quick = quick;
  o.seed = seed;
  const auto report = vg::protocol::run_mouse6d_dynamics(o);
  vg::protocol::write_dynamics_markdown(report, out.report_out, command);
  vg::protocol::write_records_csv(report.records, out.data_out);
  std::cout << "wrote " << out.report.string() << " and " << out.data.string() << " ("
            << report.records.size() << " frames)\n";
  return 0;
}

int run_robustness(const std::string& out_dir, bool overwrite, bool quick, std::uint64_t seed,
                   const std::string& device, const std::string& command) {
  ReportOutputs out =
      open_outputs(out_dir, "robustness-report.md", "robustness-raw.csv", overwrite);
  vg::protocol::RobustnessOptions o;
  o.frames = quick ? 60 : 240;
  o.seed = seed;
  if (device == "mouse6d") o.devices = {vg::protocol::RobustDevice::Mouse6d};
  if (device == "mouse4d") o.devices = {vg::protocol::RobustDevice::Mouse4d};
  const auto rows = vg::protocol::run_robustness(o);
  vg::protocol::write_robustness_markdown(rows, o.frames, out.report_out, command);
  vg::protocol::write_robustness_csv(rows, out.data_out);
  std::cout << "wrote " << out.report.string() << " and " << out.data.string() << " ("
            << rows.size() << " rows)\n";
  return 0;
}

// What each subcommand was given.
struct MeasureArgs {
  CLI::App *m4{}, *laser{}, *m6{}, *m6d{}, *robust{}, *fov{}, *tilt{};
  std::uint64_t seed{1};
  bool overwrite{false};                // the report subcommands' --overwrite
  std::string out_dir = "measure-out";  // mouse4d
  bool quick{false};
  int fpp{4};
  std::string out_laser = "measure-out";
  bool quick_laser{false};
  std::string out6 = "measure-out";
  int fpp6{4};
  std::string out6d = "measure-out";
  bool quick6d{false};
  std::string out_robust = "measure-out";
  bool quick_robust{false};
  std::string robust_device = "both";
  std::vector<std::string> samples, images;  // fov
  std::string csv;
  bool synthetic{false}, through_origin{false};
  int width{640};
  double baseline{0.1};
  double tilt_z{1.0};
};

void add_report_commands(CLI::App& app, MeasureArgs& a) {
  a.m4 = app.add_subcommand("mouse4d", "4-DOF protocol on the synthetic camera: report + CSV");
  a.m4->add_option("--out", a.out_dir, "output directory")->capture_default_str();
  a.m4->add_flag("--quick", a.quick, "fewer frames (a smoke run)");
  a.m4->add_option("--frames-per-point", a.fpp, "frames at each grid position")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  a.m4->add_option("--seed", a.seed, "noise seed")->capture_default_str();

  a.laser = app.add_subcommand("laser", "laser-pointer protocol (Table 6.1): report + CSV");
  a.laser->add_option("--out", a.out_laser, "output directory")->capture_default_str();
  a.laser->add_flag("--quick", a.quick_laser, "fewer frames (a smoke run)");
  a.laser->add_option("--seed", a.seed, "noise seed")->capture_default_str();

  a.m6 = app.add_subcommand(
      "mouse6d", "6-DOF protocol (Table 5.1 calibrated and auto-calibrated, Figure 5.3): report");
  a.m6->add_option("--out", a.out6, "output directory")->capture_default_str();
  a.m6->add_option("--frames-per-point", a.fpp6, "frames at each grid position")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  a.m6->add_option("--seed", a.seed, "noise seed")->capture_default_str();

  a.m6d = app.add_subcommand("mouse6d-dynamics",
                             "6-DOF jitter, filter lag, resolution, Z and orientation range");
  a.m6d->add_option("--out", a.out6d, "output directory")->capture_default_str();
  a.m6d->add_flag("--quick", a.quick6d, "fewer frames, coarser sweeps (a smoke run)");
  a.m6d->add_option("--seed", a.seed, "noise seed")->capture_default_str();
  a.robust = app.add_subcommand(
      "robustness", "both mice under each camera effect at 3 strengths (docs/protocol.md)");
  a.robust->add_option("--out", a.out_robust, "output directory")->capture_default_str();
  a.robust->add_flag("--quick", a.quick_robust, "60 frames per row instead of 240 (a smoke run)");
  a.robust->add_option("--device", a.robust_device, "mouse6d, mouse4d or both")
      ->check(CLI::IsMember({"mouse6d", "mouse4d", "both"}))
      ->capture_default_str();
  a.robust->add_option("--seed", a.seed, "noise seed")->capture_default_str();
  for (CLI::App* report : {a.m4, a.laser, a.m6, a.m6d, a.robust})
    report->add_flag("--overwrite", a.overwrite, "replace the reports of an earlier run in --out");
}

void add_camera_commands(CLI::App& app, MeasureArgs& a) {
  a.fov = app.add_subcommand("fov", "horizontal FOV from the device at known distances (4.5.3)");
  a.fov->add_option("--sample", a.samples, "distance_m:baseline_px (repeatable)");
  a.fov->add_option("--csv", a.csv, "CSV rows distance_m,baseline_px or distance_m,ua,va,ub,vb");
  a.fov->add_option("--image", a.images, "distance_m=image.png (repeatable)");
  a.fov->add_flag("--synthetic", a.synthetic, "measure the synthetic 37-degree camera");
  a.fov->add_option("--width", a.width, "image width (px)")->capture_default_str();
  a.fov->add_option("--baseline", a.baseline, "LED baseline (m)")->capture_default_str();
  a.fov->add_flag("--through-origin", a.through_origin,
                  "distances are measured from the centre of projection (no offset fitted)");

  a.tilt = app.add_subcommand("tilt", "4-DOF pose error against yaw (CSV on stdout)");
  a.tilt->add_option("--z", a.tilt_z, "depth (m)")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 100.0));
}

int run(const MeasureArgs& a, const std::string& command) {
  if (*a.m4) return run_mouse4d(a.out_dir, a.overwrite, a.quick, a.fpp, a.seed, command);
  if (*a.laser) return run_laser(a.out_laser, a.overwrite, a.quick_laser, a.seed, command);
  if (*a.m6) return run_mouse6d(a.out6, a.overwrite, a.fpp6, a.seed, command);
  if (*a.m6d) return run_mouse6d_dynamics(a.out6d, a.overwrite, a.quick6d, a.seed, command);
  if (*a.robust)
    return run_robustness(a.out_robust, a.overwrite, a.quick_robust, a.seed, a.robust_device,
                          command);
  if (*a.fov)
    return run_fov(a.samples, a.csv, a.images, a.synthetic, a.width, a.baseline, a.through_origin);
  if (*a.tilt) return run_tilt(a.tilt_z);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"vg-measure: the Vision Graph measurement protocol (docs/design.md 7)"};
  app.footer(
      "Exit codes: 0 done, 1 the run or an input failed (message on stderr), 2 bad command\nline "
      "or an "
      "output that exists (without --overwrite) or cannot be written. "
      "Reports: docs/protocol.md; fov: docs/pose4.md.");
  app.require_subcommand(1);
  MeasureArgs args;
  add_report_commands(app, args);
  add_camera_commands(app, args);
  if (const auto code = vg::cli::parse_command_line(app, argc, argv)) return *code;
  try {
    return run(args, command_line(argc, argv));
  } catch (const OutputRefused& e) {
    std::cerr << "vg-measure: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "vg-measure: " << e.what() << "\n";
    return 1;
  }
}
