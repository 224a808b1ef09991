// The output check every tool uses: inputs are never replaced, existing outputs only with
// --overwrite, an output folder's old files are removed before a new recording.
#include "vg/cli/output_paths.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

namespace vg::cli {
namespace {
namespace fs = std::filesystem;

class OutputPathsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("vg-cli-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path touch(const std::string& name) {
    fs::create_directories((dir_ / name).parent_path());
    std::ofstream(dir_ / name) << "x";
    return dir_ / name;
  }
  static std::string error_of(const OutputPaths& p) {
    try {
      p.check();
    } catch (const OutputPathError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

TEST_F(OutputPathsTest, AnOutputThatIsAnInputIsRefusedEvenWithOverwrite) {
  const fs::path camera = touch("cam.yaml");
  for (bool overwrite : {false, true}) {
    OutputPaths p(overwrite);
    p.add_input("--camera", camera);
    p.add_output_file("--record", dir_ / "." / "cam.yaml");
    EXPECT_NE(error_of(p).find("--record " + (dir_ / "." / "cam.yaml").string() +
                               ": is the input --camera " + camera.string()),
              std::string::npos)
        << error_of(p);
  }
}

TEST_F(OutputPathsTest, LinksToAnInputAndFilesInAnInputFolderAreInputs) {
  const fs::path frame = touch("shots/a.png");
  fs::create_symlink(frame, dir_ / "link.png");
  fs::create_hard_link(frame, dir_ / "hard.png");
  for (const char* out : {"link.png", "hard.png", "shots/a.png"}) {
    OutputPaths p(true);
    p.add_input("--images", dir_ / "shots");
    p.add_output_file("-o", dir_ / out);
    EXPECT_NE(error_of(p).find("is the input --images"), std::string::npos) << out;
  }
  OutputPaths other(true);  // another file in the input folder is no input
  other.add_input("--images", dir_ / "shots");
  other.add_output_file("-o", dir_ / "shots" / "cam.yaml");
  EXPECT_EQ(error_of(other), "");
}

TEST_F(OutputPathsTest, AnExistingOutputNeedsOverwrite) {
  const fs::path record = touch("r.jsonl");
  OutputPaths refuse(false);
  refuse.add_output_file("--record", record);
  EXPECT_EQ(error_of(refuse),
            "--record " + record.string() + ": exists; give --overwrite to replace it");
  OutputPaths replace(true);
  replace.add_output_file("--record", record);
  EXPECT_EQ(error_of(replace), "");
  OutputPaths fresh(false);
  fresh.add_output_file("--record", dir_ / "new.jsonl");
  EXPECT_EQ(error_of(fresh), "");
}

TEST_F(OutputPathsTest, TwoOutputsThatAreOneFileAreRefused) {
  OutputPaths p(false);
  p.add_output_file("--record", dir_ / "x.png");
  p.add_output_file("--preview-dump", dir_ / "sub" / ".." / "x.png");
  EXPECT_NE(error_of(p).find("is also the output --record"), std::string::npos) << error_of(p);
  OutputPaths q(false);
  q.add_output_folder("--record-video", dir_ / "rec", numbered_files(6, ".png"));
  q.add_output_file("--preview-dump", dir_ / "rec" / "000001.png");
  EXPECT_NE(error_of(q).find("is a file the output --record-video writes"), std::string::npos)
      << error_of(q);
}

TEST_F(OutputPathsTest, AFolderHoldingARecordingNeedsOverwriteAndIsClearedByIt) {
  touch("rec/000000.png");
  touch("rec/000001.png");
  touch("rec/notes.txt");
  const OwnedName owned = numbered_files(6, ".png");
  OutputPaths refuse(false);
  refuse.add_output_folder("--record-video", dir_ / "rec", owned);
  EXPECT_NE(error_of(refuse).find("holds 2 files this output writes (000000.png, ...); give "
                                  "--overwrite to replace them"),
            std::string::npos)
      << error_of(refuse);
  OutputPaths replace(true);
  replace.add_output_folder("--record-video", dir_ / "rec", owned);
  EXPECT_EQ(error_of(replace), "");
  replace.clear_folders();
  EXPECT_FALSE(fs::exists(dir_ / "rec" / "000000.png"));
  EXPECT_FALSE(fs::exists(dir_ / "rec" / "000001.png"));
  EXPECT_TRUE(fs::exists(dir_ / "rec" / "notes.txt"));  // not the recording's
}

TEST_F(OutputPathsTest, AFolderWhoseFilesAreTheRunsInputsIsRefused) {
  const fs::path frame = touch("seq/000000.png");
  OutputPaths p(true);
  p.add_input("--source", frame);
  p.add_output_folder("--record-video", dir_ / "seq", numbered_files(6, ".png"));
  EXPECT_NE(error_of(p).find("would replace 000000.png, the input --source"), std::string::npos)
      << error_of(p);
  EXPECT_TRUE(fs::exists(frame));
}

TEST_F(OutputPathsTest, UnwritablePathsAreNamedWithoutCreatingAnything) {
  EXPECT_EQ(unwritable_reason(dir_ / "none" / "x.png"),
            "the folder " + (dir_ / "none").string() + " does not exist");
  const fs::path file = touch("f");
  EXPECT_EQ(unwritable_reason(file / "x.png"), file.string() + " is not a folder");
  EXPECT_EQ(unwritable_reason(dir_), "is a folder");
  EXPECT_EQ(unwritable_reason(dir_ / "ok.png"), std::nullopt);
  EXPECT_FALSE(fs::exists(dir_ / "none"));
}

TEST(NumberedFiles, MatchOnlyTheirDigitsAndSuffix) {
  const OwnedName six = numbered_files(6, ".png");
  EXPECT_TRUE(six("000012.png"));
  EXPECT_TRUE(six("1234567.png"));
  EXPECT_FALSE(six("00012.png"));
  EXPECT_FALSE(six("00001a.png"));
  EXPECT_FALSE(six("000012.png.bak"));
}

}  // namespace
}  // namespace vg::cli
