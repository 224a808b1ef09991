#pragma once
#include <optional>

#include "vg/cli/cli11.hpp"

namespace vg::cli {

// Parses the command line into `app`. Returns the exit code the tool ends with when it must not
// go on: 0 after --help, 2 for a bad command line (CLI11's message printed on stderr). Returns
// nothing when the tool goes on.
std::optional<int> parse_command_line(CLI::App& app, int argc, const char* const* argv);

}  // namespace vg::cli
