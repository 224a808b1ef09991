#pragma once
// Plays a scenario: the scene renders off-screen, the plugin's style subscribes over DDS, the
// runner publishes the timeline's samples over DDS (loopback, the project's configuration),
// one at a time, waiting until the plugin's listener has seen each one; after each sample the
// render thread drains, applies and renders, as the viewer does. Checks run in between.
#include <filesystem>
#include <string>
#include <vector>

#include "scenario_file.hpp"

namespace vg::scenario {

struct RunOptions {
  int domain{0};
  bool update_references{false};
  std::filesystem::path out_dir;  // where failing screenshots are written ("" = not written)
  double sample_timeout_s{3.0};
};

struct CheckResult {
  std::string where;
  std::string what;
  bool passed{false};
  std::string detail;
};

struct RunReport {
  std::vector<CheckResult> checks;
  std::string fatal;      // the scenario could not be played (DDS, scene)
  bool bad_input{false};  // ... because its scene file is wrong
  std::size_t samples{0};
  bool ok() const;
};

RunReport run_scenario(const Scenario& scenario, const RunOptions& options);

// The readable report: one line per check, then the verdict.
std::string format_report(const Scenario& scenario, const RunReport& report);

}  // namespace vg::scenario
