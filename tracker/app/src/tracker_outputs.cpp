#include "tracker_outputs.hpp"

#include "vg/cli/output_paths.hpp"
#include "video_recorder.hpp"

namespace vg::app {

std::string preview_dump_path(const TrackerOptions& o, const std::string& device_id) {
  std::string dump = o.preview_dump;
  if (dump.empty() || o.devices.size() < 2) return dump;
  const auto dot = dump.rfind('.');
  return dump.substr(0, dot) + "-" + device_id + (dot == std::string::npos ? "" : dump.substr(dot));
}

namespace {

void add_inputs(cli::OutputPaths& paths, const TrackerOptions& o,
                const std::vector<std::vector<std::string>>& source_files) {
  paths.add_input("--config", o.config_file);
  for (std::size_t i = 0; i < o.devices.size(); ++i) {
    const DeviceOptions& d = o.devices[i];
    paths.add_input("--camera", d.camera_file);
    paths.add_input("--device", d.device_file);
    if (i < source_files.size())
      for (const std::string& file : source_files[i]) paths.add_input("--source", file);
  }
}

void add_outputs(cli::OutputPaths& paths, const TrackerOptions& o) {
  if (!o.record.empty()) paths.add_output_file("--record", o.record);
  for (const DeviceOptions& d : o.devices) {
    if (!d.record_video.empty())
      paths.add_output_folder("--record-video", d.record_video, VideoRecorder::owns);
    if (!d.self_calibrate.empty()) {
      if (const auto why = cli::unwritable_reason(d.self_calibrate))
        throw cli::OutputPathError("--self-calibrate " + d.self_calibrate + ": " + *why);
      paths.add_output_file("--self-calibrate", d.self_calibrate);
    }
    const std::string dump = preview_dump_path(o, d.device_id);
    if (dump.empty()) continue;
    if (const auto why = cli::unwritable_reason(dump))
      throw cli::OutputPathError("--preview-dump " + dump + ": " + *why);
    paths.add_output_file("--preview-dump", dump);
  }
}

}  // namespace

void prepare_tracker_outputs(const TrackerOptions& o,
                             const std::vector<std::vector<std::string>>& source_files) {
  cli::OutputPaths paths(o.overwrite);
  add_inputs(paths, o, source_files);
  add_outputs(paths, o);
  paths.check();
  paths.clear_folders();
}

}  // namespace vg::app
