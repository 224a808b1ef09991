// The rig file: round trip, and what is refused with the file, key and line.
#include "vg/camera/rig_file.hpp"

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <Eigen/Geometry>

namespace vg::camera {
namespace {

class RigFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("vg-rig-file-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& text) {
    const auto p = dir_ / "rig.yaml";
    std::ofstream(p) << text;
    return p.string();
  }
  std::string refusal(const std::string& text) {
    try {
      (void)read_rig_file(write(text));
    } catch (const RigFileError& e) {
      return e.what();
    }
    return "accepted";
  }
  std::filesystem::path dir_;
};

TEST_F(RigFileTest, RoundTripsExactly) {
  RigFile rig;
  rig.frame = "cam0";
  rig.cameras.push_back({"cam0", "cam0/camera.yaml", Eigen::Matrix3d::Identity(), {0, 0, 0}, 0.25});
  const Eigen::Matrix3d r =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.2, 1, -0.1).normalized()).toRotationMatrix();
  rig.cameras.push_back({"cam1", "", r, {0.41, -0.012345678901234, 0.2}, std::nullopt});
  const auto path = (dir_ / "out.yaml").string();
  write_rig_file(path, rig);
  const RigFile back = read_rig_file(path);
  EXPECT_EQ(back.frame, "cam0");
  ASSERT_EQ(back.cameras.size(), 2u);
  EXPECT_EQ(back.cameras[0].camera_file, "cam0/camera.yaml");
  EXPECT_EQ(back.cameras[0].rms_px, 0.25);
  EXPECT_EQ(back.cameras[1].position_m, rig.cameras[1].position_m);
  EXPECT_LT((back.cameras[1].rotation - r).norm(), 1e-15);
  EXPECT_FALSE(back.cameras[1].rms_px);
  EXPECT_EQ(back.find("cam1"), &back.cameras[1]);
  EXPECT_EQ(back.find("cam7"), nullptr);
}

TEST_F(RigFileTest, BadFilesAreRefusedNamingTheProblem) {
  const std::string cam = "  - {id: a, position_m: [0, 0, 0], quaternion_wxyz: [1, 0, 0, 0]}\n";
  EXPECT_EQ(refusal("frame: a\ncameras:\n" + cam), "accepted");
  EXPECT_THAT(refusal("frame: a\ncameras: []\n"),
              ::testing::HasSubstr("'cameras' must be a non-empty list"));
  EXPECT_THAT(refusal("frame: a\ncameras:\n" + cam + cam),
              ::testing::HasSubstr("camera id 'a' given twice (line 4)"));
  EXPECT_THAT(refusal("cameras:\n  - {id: a, position_m: [0, 0], quaternion_wxyz: [1, 0, 0, 0]}\n"),
              ::testing::HasSubstr("'position_m' must be a list of 3 numbers"));
  EXPECT_THAT(
      refusal("cameras:\n  - {id: a, position_m: [0, 0, 0], quaternion_wxyz: [1, 1, 0, 0]}\n"),
      ::testing::HasSubstr("'quaternion_wxyz' is not a unit quaternion"));
  EXPECT_THAT(
      refusal("cameras:\n  - {id: a, position_m: [0, .nan, 0], quaternion_wxyz: [1, 0, 0, 0]}\n"),
      ::testing::HasSubstr("not a finite number"));
  EXPECT_THAT(refusal("frame: a\nextra: 1\ncameras:\n" + cam),
              ::testing::HasSubstr("unknown key 'extra' (line 2)"));
  EXPECT_THAT(refusal("cameras:\n  - {id: a, pos: [0, 0, 0]}\n"),
              ::testing::HasSubstr("unknown key 'pos'"));
  EXPECT_THAT(refusal("cameras: [\n"), ::testing::HasSubstr("not valid YAML"));
  EXPECT_THAT(refusal("- 1\n"), ::testing::HasSubstr("must be a YAML map"));
  EXPECT_THROW((void)read_rig_file((dir_ / "missing.yaml").string()), RigFileError);
}

}  // namespace
}  // namespace vg::camera
