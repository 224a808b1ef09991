// What vg-tracker --help and vg-calibrate --help tell a user: the defaults, and examples that
// name files the repository has.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <regex>

#include "run_command.hpp"

namespace vg::app {
namespace {

class Help : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::scratch_dir_for_test("vg-help"); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string help_of(const char* exe) {
    const auto r = testing::run_command(std::string(exe) + " --help", dir_);
    EXPECT_EQ(r.code, 0) << r.err;
    return r.out;
  }
  std::filesystem::path dir_;
};

// The help line of an option (its description may wrap to the next lines).
std::string line_of(const std::string& help, const std::string& option) {
  const auto at = help.find("  " + option + " ");
  if (at == std::string::npos) return "";
  const auto next_option = help.find("\n  -", at + 1);
  return help.substr(at, next_option == std::string::npos ? std::string::npos : next_option - at);
}

TEST_F(Help, TrackerShowsTheDefaults) {
  const std::string h = help_of(VG_TRACKER_EXE);
  EXPECT_NE(line_of(h, "--mode").find("required"), std::string::npos) << h;
  EXPECT_NE(line_of(h, "--filter").find("default oneeuro"), std::string::npos) << h;
  EXPECT_NE(line_of(h, "--threshold").find("default: the mode's own"), std::string::npos) << h;
  EXPECT_NE(line_of(h, "--status-interval").find("default 1"), std::string::npos) << h;
  EXPECT_NE(line_of(h, "--preview-dump").find("FILE-<device>.png"), std::string::npos) << h;
  for (const char* key : {"frames=", "fps=", "loop=", "seed=", "noise=", "read_noise=", "ambient=",
                          "blur=", "rig=", "camera="})
    EXPECT_NE(h.find(key), std::string::npos) << key << " not in the SRC help";
}

TEST_F(Help, TrackerExampleConfigFilesExist) {
  const char* src = std::getenv("VG_SOURCE_DIR");
  ASSERT_NE(src, nullptr);
  const std::string h = help_of(VG_TRACKER_EXE);
  const std::regex config(R"(--config (\S+\.yaml))");
  int n = 0;
  for (auto it = std::sregex_iterator(h.begin(), h.end(), config); it != std::sregex_iterator();
       ++it, ++n)
    EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(src) / (*it)[1].str()))
        << (*it)[1].str() << " named in --help does not exist";
  EXPECT_GE(n, 1);
}

TEST_F(Help, CalibrateShowsTheDefaults) {
  const std::string h = help_of(VG_CALIBRATE_EXE);
  EXPECT_NE(line_of(h, "--board").find("}=chessboard"), std::string::npos) << h;
  EXPECT_NE(line_of(h, "--cols").find("]=9"), std::string::npos) << h;
  EXPECT_NE(line_of(h, "--rows").find("]=6"), std::string::npos) << h;
  EXPECT_NE(line_of(h, "--pitch-mm").find("FLOAT=25 "), std::string::npos) << h;
  EXPECT_NE(line_of(h, "--views").find("]=15"), std::string::npos) << h;
  EXPECT_NE(line_of(h, "--interval").find("FLOAT=1 "), std::string::npos) << h;
}

// vg-echo's documented exit codes: --help 0, a bad command line 2 (not CLI11's own codes).
TEST_F(Help, EchoExitsTwoOnABadCommandLine) {
  const auto help = testing::run_command(std::string(VG_ECHO_EXE) + " --help", dir_);
  EXPECT_EQ(help.code, 0) << help.err;
  EXPECT_NE(help.out.find("Exit codes: 0 done, 2 bad command line"), std::string::npos) << help.out;
  for (const char* bad : {" --domain 999", " --count -1", " --no-such-flag", " --duration x"}) {
    const auto r = testing::run_command(std::string(VG_ECHO_EXE) + bad, dir_);
    EXPECT_EQ(r.code, 2) << bad << ": " << r.err;
    EXPECT_FALSE(r.err.empty()) << bad;
  }
}

// --domain's default as the tools take it (vg::dds::domain_or_env): VG_DOMAIN, then
// VG_TEST_DOMAIN, then 0; the help says so, and vg-echo uses VG_TEST_DOMAIN without VG_DOMAIN.
TEST_F(Help, DomainDefaultNamesTheVariablesTheToolsRead) {
  for (const char* exe : {VG_TRACKER_EXE, VG_ECHO_EXE})
    EXPECT_NE(line_of(help_of(exe), "--domain").find("default VG_DOMAIN, VG_TEST_DOMAIN or 0"),
              std::string::npos)
        << exe;
  const auto r = testing::run_command(
      "env -u VG_DOMAIN VG_TEST_DOMAIN=37 " + std::string(VG_ECHO_EXE) + " --duration 0.1", dir_);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("listening on domain 37 "), std::string::npos) << r.err;
}

}  // namespace
}  // namespace vg::app
