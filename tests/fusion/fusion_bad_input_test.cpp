// vg-fuse's refusals: each bad input is named with its option and value, with the documented
// exit status (docs/fusion.md, "vg-fuse"), and nothing is written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../app/run_command.hpp"

namespace vg::app {
namespace {

using testing::quote;
using testing::run_command;

class FusionBadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::scratch_dir_for_test("vg-fuse-bad");
    std::ofstream(dir_ / "rig.yaml")
        << "frame: room\ncameras:\n  - id: cam0\n    position_m: [0, 0, 0]\n"
           "    quaternion_wxyz: [1, 0, 0, 0]\n";
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  testing::CommandResult fuse(const std::string& args) {
    return run_command(std::string(VG_FUSE_EXE) + " " + args, dir_);
  }
  std::string path(const std::string& name) { return quote((dir_ / name).string()); }
  std::filesystem::path dir_;
};

TEST_F(FusionBadInput, CommandLineErrorsExitTwo) {
  auto r = fuse("");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--rig is required"), std::string::npos) << r.err;
  r = fuse("--rig " + path("rig.yaml") + " --window-ms -1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--window-ms"), std::string::npos) << r.err;
  r = fuse("--rig " + path("rig.yaml") + " --clock utc");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--clock"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("utc"), std::string::npos) << r.err;
  std::ofstream(dir_ / "a.jsonl") << "";
  r = fuse("--rig " + path("rig.yaml") + " --replay " + path("a.jsonl"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--replay: needs --record FILE"), std::string::npos) << r.err;
  r = fuse("--help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("Exit codes"), std::string::npos);
}

TEST_F(FusionBadInput, RigFileErrorsExitThreeNamingTheFileAndKey) {
  auto r = fuse("--rig " + path("missing.yaml"));
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.err.find("vg-fuse: --rig: rig file"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("missing.yaml"), std::string::npos) << r.err;
  std::ofstream(dir_ / "bad.yaml")
      << "frame: room\ncameras:\n  - id: cam0\n    position_m: [0, 0]\n"
         "    quaternion_wxyz: [1, 0, 0, 0]\n";
  r = fuse("--rig " + path("bad.yaml"));
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.err.find("position_m"), std::string::npos) << r.err;
}

TEST_F(FusionBadInput, ABadReplayedRecordExitsThreeAndAnInputAsOutputFour) {
  std::ofstream(dir_ / "broken.jsonl") << "{\"topic\":\"observation6\"}\n";
  auto r = fuse("--rig " + path("rig.yaml") + " --replay " + path("broken.jsonl") + " --record " +
                path("out.jsonl"));
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.err.find("vg-fuse: --replay: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("line 1"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "out.jsonl"));  // read before anything is written
  r = fuse("--rig " + path("rig.yaml") + " --replay " + path("broken.jsonl") + " --record " +
           path("rig.yaml"));
  EXPECT_EQ(r.code, 4);
  EXPECT_NE(r.err.find("--record"), std::string::npos) << r.err;
  std::ofstream(dir_ / "exists.jsonl") << "x\n";
  r = fuse("--rig " + path("rig.yaml") + " --replay " + path("broken.jsonl") + " --record " +
           path("exists.jsonl"));
  EXPECT_EQ(r.code, 4);
  EXPECT_NE(r.err.find("--overwrite"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace vg::app
