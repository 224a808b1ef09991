#include "vg/cli/parse.hpp"

#include <gtest/gtest.h>

namespace vg::cli {
namespace {

struct Tool {
  CLI::App app{"tool"};
  int count = 1;
  Tool() { app.add_option("--count", count)->check(CLI::Range(1, 9)); }
};

TEST(ParseCommandLine, AGoodCommandLineGoesOnWithItsValues) {
  Tool t;
  const char* argv[] = {"tool", "--count", "4"};
  EXPECT_EQ(parse_command_line(t.app, 3, argv), std::nullopt);
  EXPECT_EQ(t.count, 4);
}

TEST(ParseCommandLine, HelpEndsWithZeroAndABadCommandLineWithTwo) {
  Tool help;
  const char* ask[] = {"tool", "--help"};
  EXPECT_EQ(parse_command_line(help.app, 2, ask), 0);

  Tool out_of_range;
  const char* bad_value[] = {"tool", "--count", "10"};
  EXPECT_EQ(parse_command_line(out_of_range.app, 3, bad_value), 2);

  Tool unknown;
  const char* bad_option[] = {"tool", "--size", "3"};
  EXPECT_EQ(parse_command_line(unknown.app, 3, bad_option), 2);
}

}  // namespace
}  // namespace vg::cli
