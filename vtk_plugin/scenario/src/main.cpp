// vg-scenario: plays interaction scenarios against the VTK plugin over DDS, off-screen.
//   vg-scenario SCENARIO.json... [--domain N] [--update-references] [--out DIR]
// Exit status: 0 all checks passed, 1 a check failed or the scenario could not be played,
// 2 a scenario or scene file is wrong (the message names file, line and what is wrong).
#include <iostream>

#include "vg/cli/parse.hpp"

#include "scenario_file.hpp"
#include "scenario_runner.hpp"
#include "vg/dds/participant.hpp"
#include "vg/scene/json_file.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Plays Vision Graph interaction scenarios against the VTK plugin over DDS"};
  std::vector<std::string> files;
  int domain = -1;
  vg::scenario::RunOptions options;
  std::string out;
  app.add_option("scenarios", files, "scenario JSON files")->required()->check(CLI::ExistingFile);
  app.add_option("--domain", domain,
                 "DDS domain id 0..232 (default: VG_DOMAIN, VG_TEST_DOMAIN or 0)")
      ->check(CLI::Range(0, 232));
  app.add_flag("--update-references", options.update_references,
               "write the screenshots as the new reference images");
  app.add_option("--out", out, "directory for the screenshots of failing image checks");
  if (const auto code = vg::cli::parse_command_line(app, argc, argv)) return *code;
  try {
    options.domain = static_cast<int>(vg::dds::domain_or_env(domain));
  } catch (const std::exception& e) {
    std::cerr << "vg-scenario: " << e.what() << "\n";
    return 2;
  }
  options.out_dir = out;
  bool ok = true;
  for (const auto& f : files) {
    vg::scenario::Scenario scenario;
    try {
      scenario = vg::scenario::load_scenario(f);
    } catch (const vg::scene::JsonFileError& e) {
      std::cerr << "vg-scenario: " << e.what() << "\n";
      return 2;
    } catch (const std::exception& e) {  // a reader's error without a location
      std::cerr << "vg-scenario: " << f << ": " << e.what() << "\n";
      return 2;
    }
    const auto report = vg::scenario::run_scenario(scenario, options);
    std::cout << vg::scenario::format_report(scenario, report) << std::flush;
    if (report.bad_input) return 2;
    ok = ok && report.ok();
  }
  return ok ? 0 : 1;
}
