#pragma once
// What one vg-tracker run writes, checked against what it reads before anything is written
// (vg::cli::OutputPaths): --record, --record-video and --preview-dump never replace the
// config, a camera or device file or a source's files; an existing output needs --overwrite.
#include <string>
#include <vector>

#include "tracker_options.hpp"

namespace vg::app {

// The --preview-dump file of one device: FILE.png, or FILE-<device>.png with several devices.
std::string preview_dump_path(const TrackerOptions& o, const std::string& device_id);

// Throws vg::cli::OutputPathError naming the option and the path; with --overwrite, then
// removes the old frames of every --record-video folder. source_files: the files each
// device's source reads, in the order of o.devices.
void prepare_tracker_outputs(const TrackerOptions& o,
                             const std::vector<std::vector<std::string>>& source_files);

}  // namespace vg::app
