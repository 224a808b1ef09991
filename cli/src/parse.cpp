#include "vg/cli/parse.hpp"

namespace vg::cli {

std::optional<int> parse_command_line(CLI::App& app, int argc, const char* const* argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;  // 2, not CLI11's own codes (100 and up)
  }
  return std::nullopt;
}

}  // namespace vg::cli
