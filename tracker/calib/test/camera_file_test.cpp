#include "vg/calib/camera_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace vg::calib {
namespace {

class CameraFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("vg-camfile-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const auto p = (dir_ / name).string();
    std::ofstream(p) << text;
    return p;
  }
  std::string error_of(const std::string& path) {
    try {
      read_camera_file(path);
    } catch (const CameraFileError& e) {
      return e.what();
    }
    return "no error";
  }
  std::filesystem::path dir_;
};

// As OpenCV's calibration sample (samples/cpp/calibration.cpp) writes it.
const char* kOpenCvFile = R"(%YAML:1.0
---
calibration_time: "Sat 12 Dec 2026"
image_width: 640
image_height: 480
flags: 0
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 6.5e+02, 0., 3.195e+02, 0., 6.4e+02, 2.395e+02, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 5
   cols: 1
   dt: d
   data: [ -0.21, 0.05, 0.001, -0.002, 0. ]
avg_reprojection_error: 0.21
)";

const char* kRosFile = R"(image_width: 1280
image_height: 720
camera_name: head_camera
camera_matrix:
  rows: 3
  cols: 3
  data: [900.5, 0, 640.2, 0, 901.5, 360.8, 0, 0, 1]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [0.1, -0.2, 0, 0, 0.03]
rectification_matrix:
  rows: 3
  cols: 3
  data: [1, 0, 0, 0, 1, 0, 0, 0, 1]
projection_matrix:
  rows: 3
  cols: 4
  data: [900.5, 0, 640.2, 0, 0, 901.5, 360.8, 0, 0, 0, 1, 0]
)";

TEST_F(CameraFile, ReadsOpenCvCalibrationSampleOutput) {
  const CameraModel m = read_camera_file(write("cam.yaml", kOpenCvFile));
  EXPECT_EQ(m.image_width, 640);
  EXPECT_EQ(m.image_height, 480);
  EXPECT_DOUBLE_EQ(m.fx(), 650);
  EXPECT_DOUBLE_EQ(m.fy(), 640);
  EXPECT_DOUBLE_EQ(m.cx(), 319.5);
  ASSERT_EQ(m.distortion.size(), 5u);
  EXPECT_DOUBLE_EQ(m.distortion[0], -0.21);
}

TEST_F(CameraFile, ReadsRosCameraInfo) {
  const CameraModel m = read_camera_file(write("ros.yaml", kRosFile));
  EXPECT_EQ(m.image_width, 1280);
  EXPECT_DOUBLE_EQ(m.fy(), 901.5);
  EXPECT_DOUBLE_EQ(m.cy(), 360.8);
  ASSERT_EQ(m.distortion.size(), 5u);
  EXPECT_DOUBLE_EQ(m.distortion[4], 0.03);
}

TEST_F(CameraFile, WriteThenReadRoundTripsAndLeavesNoTemporary) {
  CameraModel m;
  m.camera_matrix = cv::Matx33d(612.25, 0, 321.5, 0, 611.75, 239.25, 0, 0, 1);
  m.distortion = {-0.2, 0.04, 0.0005, -0.0007};
  m.image_width = 640;
  m.image_height = 480;
  const auto path = (dir_ / "out.yaml").string();
  write_camera_file(path, m, CalibrationInfo{0.12, 7, "chessboard 9x6, 30 mm"});
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir_), {}), 1);
  std::ifstream in(path);
  std::string first;
  std::getline(in, first);
  EXPECT_EQ(first, "%YAML:1.0");  // OpenCV FileStorage format
  const CameraModel back = read_camera_file(path);
  EXPECT_EQ(back.image_size(), m.image_size());
  for (int i = 0; i < 9; ++i) EXPECT_DOUBLE_EQ(back.camera_matrix.val[i], m.camera_matrix.val[i]);
  EXPECT_EQ(back.distortion, m.distortion);
}

TEST_F(CameraFile, WriteIntoAMissingFolderFailsCleanly) {
  CameraModel m = camera_from_fov(37, 640, 480);
  EXPECT_THROW(write_camera_file((dir_ / "no" / "such" / "cam.yaml").string(), m), CameraFileError);
}

TEST_F(CameraFile, MissingKeysAreNamed) {
  std::string text = kOpenCvFile;
  const auto cut = text.find("distortion_coefficients");
  EXPECT_NE(
      error_of(write("a.yaml", text.substr(0, cut))).find("missing key 'distortion_coefficients'"),
      std::string::npos);
  std::string no_width = kRosFile;
  no_width.erase(0, no_width.find('\n') + 1);
  const std::string e = error_of(write("b.yaml", no_width));
  EXPECT_NE(e.find("missing key 'image_width'"), std::string::npos) << e;
  EXPECT_NE(e.find("b.yaml"), std::string::npos) << e;
}

TEST_F(CameraFile, BadContentsAreClearErrors) {
  EXPECT_NE(error_of((dir_ / "absent.yaml").string()).find("cannot be read"), std::string::npos);
  EXPECT_NE(error_of(write("c.yaml", "camera_matrix: [1, 2\n")).find("not valid YAML"),
            std::string::npos);
  EXPECT_NE(error_of(write("d.yaml", "just a string\n")).find("not a YAML map"), std::string::npos);
  std::string two_by_two = kRosFile;
  two_by_two.replace(
      two_by_two.find("rows: 3\n  cols: 3\n  data: [900.5, 0, 640.2, 0, 901.5, 360.8, 0, 0, 1]"),
      std::string("rows: 3\n  cols: 3\n  data: [900.5, 0, 640.2, 0, 901.5, 360.8, 0, 0, 1]").size(),
      "rows: 2\n  cols: 2\n  data: [900.5, 0, 0, 901.5]");
  EXPECT_NE(error_of(write("e.yaml", two_by_two)).find("'camera_matrix' must be 3x3"),
            std::string::npos);
  std::string short_data = kRosFile;
  short_data.replace(short_data.find("[0.1, -0.2, 0, 0, 0.03]"), 23, "[0.1, -0.2]");
  EXPECT_NE(error_of(write("f.yaml", short_data)).find("has 2 values for 1x5"), std::string::npos);
  std::string negative = kRosFile;
  negative.replace(negative.find("900.5, 0, 640.2"), 5, "-900.");
  EXPECT_NE(error_of(write("g.yaml", negative)).find("non-positive focal length"),
            std::string::npos);
  std::string fisheye = kRosFile;
  fisheye.replace(fisheye.find("plumb_bob"), 9, "equidistant");
  EXPECT_NE(error_of(write("h.yaml", fisheye)).find("not supported"), std::string::npos);
}

TEST_F(CameraFile, WrongImageSizeIsRefused) {
  const auto path = write("cam.yaml", kOpenCvFile);
  const CameraModel m = read_camera_file(path);
  EXPECT_NO_THROW(check_image_size(m, 640, 480, path));
  try {
    check_image_size(m, 1280, 720, path);
    FAIL();
  } catch (const CameraFileError& e) {
    EXPECT_NE(std::string(e.what()).find("calibrated for 640x480 but the source gives 1280x720"),
              std::string::npos);
  }
}

TEST(CameraModelFov, ThesisModelFromFieldOfView) {
  const CameraModel m = camera_from_fov(37.0, 640, 480);
  EXPECT_NEAR(m.fx(), 320.0 / std::tan(18.5 * M_PI / 180.0), 1e-9);
  EXPECT_DOUBLE_EQ(m.fx(), m.fy());
  EXPECT_DOUBLE_EQ(m.cx(), 319.5);
  EXPECT_DOUBLE_EQ(m.cy(), 239.5);
  EXPECT_NEAR(m.horizontal_fov_deg(), 37.0, 1e-9);
  EXPECT_TRUE(m.distortion.empty());
  EXPECT_THROW(camera_from_fov(0, 640, 480), std::invalid_argument);
  EXPECT_THROW(camera_from_fov(200, 640, 480), std::invalid_argument);
}

}  // namespace
}  // namespace vg::calib
