#include "extrinsics_command.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include "vg/cli/parse.hpp"

#include "vg/calib/extrinsics.hpp"
#include "vg/camera/rig_file.hpp"
#include "vg/cli/output_paths.hpp"
#include "vg/record/jsonl_reader.hpp"

namespace vg::calib::app {
namespace {

enum Exit { kOk = 0, kUsage = 2, kInput = 3, kCalibration = 4, kOutput = 5 };

struct Options {
  std::vector<std::string> records;
  std::string output;
  std::string device;
  double max_gap_ms{1.0};
  std::string match{"stamp"};  // stamp | frame
  int min_instants{20};
  int max_instants{150};
  bool overwrite{false};
};

// --match frame: the frame index stands for the stamp (frames of synchronised cameras replayed
// from image sequences, whose stamps are the time they were read).
CameraView view_of(const record::Observation6Sample& o, bool by_frame) {
  CameraView v;
  v.capture_ns = by_frame ? o.header.frame : o.header.capture_ns;
  if (o.state == record::TrackingState::Tracking && o.position_m && o.quaternion_wxyz) {
    const auto& q = *o.quaternion_wxyz;
    v.device_pose =
        RigidPose{Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix(),
                  Eigen::Vector3d((*o.position_m)[0], (*o.position_m)[1], (*o.position_m)[2])};
  }
  for (const auto& p : o.points)
    v.points.push_back({Eigen::Vector3d(p.model_m[0], p.model_m[1], p.model_m[2]),
                        Eigen::Vector2d(p.normalised[0], p.normalised[1]), p.sigma});
  return v;
}

// Every observation6 sample of the records, grouped by camera id in the order the cameras
// first appear (the first is the reference). Throws std::runtime_error (input).
std::vector<CameraViews> read_views(const Options& o) {
  std::vector<CameraViews> cams;
  std::map<std::string, std::size_t> index;
  std::set<std::string> devices;
  for (const auto& path : o.records) {
    for (const auto& sample : record::JsonlReader::read_all(path)) {
      const auto* obs = std::get_if<record::Observation6Sample>(&sample);
      if (!obs) continue;
      if (!o.device.empty() && obs->header.device != o.device) continue;
      devices.insert(obs->header.device);
      auto [it, fresh] = index.try_emplace(obs->camera, cams.size());
      if (fresh) cams.push_back({obs->camera, {}});
      cams[it->second].views.push_back(view_of(*obs, o.match == "frame"));
    }
  }
  if (devices.size() > 1)
    throw std::runtime_error("the records hold observations of several devices (" +
                             *devices.begin() + ", " + *std::next(devices.begin()) +
                             ", ...): give --device");
  if (cams.empty())
    throw std::runtime_error(
        "no observation6 samples in the records (record with vg-tracker --publish-observations)");
  return cams;
}

camera::RigFile rig_of(const ExtrinsicsResult& r) {
  camera::RigFile rig;
  rig.frame = r.cameras.front().id;
  for (const auto& c : r.cameras)
    rig.cameras.push_back({c.id, "", c.pose.rotation, c.pose.translation, std::nullopt});
  return rig;
}

void report(const ExtrinsicsResult& r) {
  std::printf("%zu cameras, %d instants in the adjustment, %d iterations, RMS %.3f -> %.3f sigma\n",
              r.cameras.size(), r.instants, r.iterations, r.initial_rms_sigma, r.final_rms_sigma);
  for (const auto& c : r.cameras) {
    const Eigen::AngleAxisd aa(c.pose.rotation);
    if (&c == &r.cameras.front()) {
      std::printf("%s: the rig's frame, %d points, RMS %.3g normalised (%.3f sigma)\n",
                  c.id.c_str(), c.residuals, c.rms_normalised, c.rms_sigma);
      continue;
    }
    std::printf(
        "%s: %d instants shared with %s, %d points, RMS %.3g normalised (%.3f sigma), position "
        "[%.5f, %.5f, %.5f] m, rotation %.4f deg\n",
        c.id.c_str(), c.shared_instants, r.cameras.front().id.c_str(), c.residuals,
        c.rms_normalised, c.rms_sigma, c.pose.translation.x(), c.pose.translation.y(),
        c.pose.translation.z(), aa.angle() * 180.0 / std::numbers::pi);
  }
}

void add_options(CLI::App& app, Options& o) {
  app.footer(R"(Example:
  vg-tracker --mode mouse6d --camera cam0.yaml --source ... --publish-observations --camera-id cam0 --record cam0.jsonl
  vg-tracker --mode mouse6d --camera cam1.yaml --source ... --publish-observations --camera-id cam1 --record cam1.jsonl
  vg-calibrate extrinsics cam0.jsonl cam1.jsonl -o rig.yaml
The cameras are told apart by their camera id; the first one met is the rig's frame. Exit
codes: 0 written, 2 usage, 3 unreadable record or no observations, 4 rig refused (too little
overlap) or not solved, 5 output not writable.)");
  app.add_option("records", o.records, "records (JSONL) holding observation6 samples")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("-o,--output", o.output, "rig file to write (YAML)")->required();
  app.add_option("--device", o.device, "the device's id (needed when the records hold several)");
  app.add_option("--match", o.match,
                 "stamp: views are one instant by capture stamp (--max-gap-ms); frame: by frame "
                 "index, for synchronised cameras replayed from image sequences (vg-synth --rig)")
      ->capture_default_str()
      ->check(CLI::IsMember({"stamp", "frame"}));
  app.add_option("--max-gap-ms", o.max_gap_ms,
                 "views of two cameras are one instant when their capture stamps differ by at "
                 "most this")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1000.0));
  app.add_option("--min-instants", o.min_instants,
                 "instants each camera must share with the first, or the rig is refused")
      ->capture_default_str()
      ->check(CLI::Range(3, 100000));
  app.add_option("--max-instants", o.max_instants, "instants in the bundle adjustment")
      ->capture_default_str()
      ->check(CLI::Range(3, 2000));
  app.add_flag("--overwrite", o.overwrite, "replace an existing rig file");
}

}  // namespace

int extrinsics_main(int argc, char** argv) {
  CLI::App app{
      "vg-calibrate extrinsics: each camera's pose in the first camera's frame, from "
      "the 6-DOF device seen by several cameras at once"};
  Options o;
  add_options(app, o);
  if (const auto code = vg::cli::parse_command_line(app, argc - 1, argv + 1)) return *code;
  try {
    cli::OutputPaths paths(o.overwrite);
    for (const auto& r : o.records) paths.add_input("records", r);
    paths.add_output_file("--output", o.output);
    paths.check();
  } catch (const cli::OutputPathError& e) {
    std::cerr << "vg-calibrate extrinsics: " << e.what() << '\n';
    return kUsage;
  }
  std::vector<CameraViews> cams;
  try {
    cams = read_views(o);
  } catch (const std::exception& e) {
    std::cerr << "vg-calibrate extrinsics: " << e.what() << '\n';
    return kInput;
  }
  ExtrinsicsOptions options;
  options.max_stamp_gap_ns =
      o.match == "frame" ? 0 : static_cast<std::int64_t>(std::llround(o.max_gap_ms * 1e6));
  options.min_shared_instants = o.min_instants;
  options.max_instants = o.max_instants;
  ExtrinsicsResult result;
  try {
    result = calibrate_extrinsics(cams, options);
  } catch (const std::exception& e) {
    std::cerr << "vg-calibrate extrinsics: " << e.what() << '\n';
    return kCalibration;
  }
  report(result);
  try {
    camera::write_rig_file(o.output, rig_of(result));
  } catch (const std::exception& e) {
    std::cerr << "vg-calibrate extrinsics: " << e.what() << '\n';
    return kOutput;
  }
  std::printf("wrote %s\n", o.output.c_str());
  return kOk;
}

}  // namespace vg::calib::app
