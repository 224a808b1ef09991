#pragma once
// Runs a command through the shell and captures its exit code, stdout and stderr (tests only).
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace vg::app::testing {

struct CommandResult {
  int code{-1};
  std::string out;
  std::string err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A fresh folder for the running test: TMPDIR/PREFIX-PID-TESTNAME, created empty. A folder of
// that name left by an earlier process that had the same PID is removed first (its outputs
// would make the tools refuse to overwrite them).
inline std::filesystem::path scratch_dir_for_test(const std::string& prefix) {
  const auto dir = std::filesystem::temp_directory_path() /
                   (prefix + "-" + std::to_string(::getpid()) + "-" +
                    ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

inline CommandResult run_command(const std::string& cmd, const std::filesystem::path& scratch) {
  const auto out = scratch / "cmd.out", err = scratch / "cmd.err";
  const std::string full = cmd + " >" + quote(out.string()) + " 2>" + quote(err.string());
  const int status = std::system(full.c_str());
  CommandResult r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

}  // namespace vg::app::testing
