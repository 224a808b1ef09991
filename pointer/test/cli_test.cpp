// vg-pointer's command line and display: a bad region, button or option is refused naming the
// value (exit 2); a display that cannot be opened is named (exit 4).
#include <gtest/gtest.h>

#include "run_command.hpp"

namespace vg::app {
namespace {

TEST(VgPointerCli, BadOptionsAreRefusedNamingTheValue) {
  const auto dir = testing::scratch_dir_for_test("vg-pointer-cli");
  const std::string exe = VG_POINTER_EXE;
  struct Case {
    std::string args, message;
  };
  for (const Case& c :
       {Case{"--region 1,2,3", "--region: '1,2,3': expected X,Y,W,H (four integers)"},
        Case{"--region 0,0,0,10", "--region: '0,0,0,10': X, Y must be 0..65535 and W, H 1..65535"},
        Case{"--button 0", "--button: Value 0 not in range 1 to 9"},
        Case{"--domain 300", "--domain: Value 300 not in range 0 to 232"},
        Case{"--bogus", "--bogus"}}) {
    const auto r = testing::run_command(exe + " " + c.args, dir);
    EXPECT_EQ(r.code, 2) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << ": " << r.err;
  }
}

TEST(VgPointerCli, AnUnusableDisplayIsNamed) {
  const auto dir = testing::scratch_dir_for_test("vg-pointer-cli");
  const auto r = testing::run_command(std::string(VG_POINTER_EXE) + " --display :7777", dir);
  EXPECT_EQ(r.code, 4);
  EXPECT_NE(r.err.find("vg-pointer: cannot open X display ':7777'"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace vg::app
