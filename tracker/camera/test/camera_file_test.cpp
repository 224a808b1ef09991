#include "vg/camera/camera_file.hpp"
#include "vg/camera/distortion_check.hpp"
#include "vg/testing/mutate_text.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

namespace vg::camera {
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
  EXPECT_EQ(m.width(), 640);
  EXPECT_EQ(m.height(), 480);
  EXPECT_DOUBLE_EQ(m.fx(), 650);
  EXPECT_DOUBLE_EQ(m.fy(), 640);
  EXPECT_DOUBLE_EQ(m.cx(), 319.5);
  ASSERT_EQ(m.distortion().size(), 5u);
  EXPECT_DOUBLE_EQ(m.distortion()[0], -0.21);
}

TEST_F(CameraFile, ReadsRosCameraInfo) {
  const CameraModel m = read_camera_file(write("ros.yaml", kRosFile));
  EXPECT_EQ(m.width(), 1280);
  EXPECT_DOUBLE_EQ(m.fy(), 901.5);
  EXPECT_DOUBLE_EQ(m.cy(), 360.8);
  ASSERT_EQ(m.distortion().size(), 5u);
  EXPECT_DOUBLE_EQ(m.distortion()[4], 0.03);
}

TEST_F(CameraFile, WriteThenReadRoundTripsAndLeavesNoTemporary) {
  const CameraModel m({612.25, 611.75, 321.5, 239.25}, {640, 480}, {-0.2, 0.04, 0.0005, -0.0007});
  const auto path = (dir_ / "out.yaml").string();
  write_camera_file(path, m, CalibrationInfo{0.12, 7, "chessboard 9x6, 30 mm"});
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir_), {}), 1);
  std::ifstream in(path);
  std::string first;
  std::getline(in, first);
  EXPECT_EQ(first, "%YAML:1.0");  // OpenCV FileStorage format
  const CameraModel back = read_camera_file(path);
  EXPECT_EQ(back.image_size(), m.image_size());
  for (int i = 0; i < 9; ++i)
    EXPECT_DOUBLE_EQ(back.camera_matrix().val[i], m.camera_matrix().val[i]);
  EXPECT_EQ(back.distortion(), m.distortion());
}

TEST_F(CameraFile, WriteIntoAMissingFolderFailsCleanly) {
  const CameraModel m = from_fov(640, 480, 37 * M_PI / 180);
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

// distortion_problem of a 640x480 camera.
std::optional<std::string> lens_problem(double fx, double fy, double cx, double cy,
                                        const std::vector<double>& distortion, double skew = 0) {
  return distortion_problem({fx, fy, cx, cy, skew}, {640, 480}, distortion);
}

TEST(DistortionCheck, RealAndShippedLensesAreAccepted) {
  // Zhang's published camera (../shared/data/zhang/README.md).
  EXPECT_EQ(lens_problem(832.5, 832.53, 303.959, 206.585, {-0.228601, 0.190353, 0, 0}, 0.204494),
            std::nullopt);
  // The synthetic camera of the tests and the protocol: 37 deg, k1 = -0.2.
  const double f = 320 / std::tan(18.5 * M_PI / 180);
  EXPECT_EQ(lens_problem(f, f, 319.5, 239.5, {-0.2, 0, 0, 0, 0}), std::nullopt);
  // A rational-model fit with numerator and denominator terms that largely cancel.
  EXPECT_EQ(lens_problem(400, 400, 319.5, 239.5, {25, -10, 0.001, -0.002, 3, 25.5, -9, 4}),
            std::nullopt);
  EXPECT_EQ(lens_problem(650, 640, 319.5, 239.5, {}), std::nullopt);
}

// Focal lengths whose field of view no pinhole camera has: 1.5 px (179 degrees) and 1e300 px
// (3e-296 degrees) over 640 and 480 px; the synthetic 37-degree camera and Zhang's pass.
TEST(DistortionCheck, FocalLengthsGiveAFieldOfViewOfOneTo170Degrees) {
  const auto wide = field_of_view_problem({1.5, 1.5, 319.5, 239.5, 0}, {640, 480});
  ASSERT_TRUE(wide);
  EXPECT_NE(wide->find("'camera_matrix' fx 1.5 px gives a field of view of 179.463 degrees over "
                       "640 px (1 to 170 are allowed"),
            std::string::npos)
      << *wide;
  const auto narrow = field_of_view_problem({900, 1e300, 319.5, 239.5, 0}, {640, 480});
  ASSERT_TRUE(narrow);
  EXPECT_NE(narrow->find("'camera_matrix' fy 1e+300 px gives a field of view of 2.75"),
            std::string::npos)
      << *narrow;
  EXPECT_EQ(field_of_view_problem({832.5, 832.53, 303.959, 206.585, 0}, {640, 480}), std::nullopt);
  // The limits themselves: 170 degrees over 640 px is fx 28.0, 1 degree is fx 36667.
  EXPECT_EQ(field_of_view_problem({28.1, 28.1, 319.5, 239.5, 0}, {640, 480}), std::nullopt);
  EXPECT_TRUE(field_of_view_problem({27.9, 27.9, 319.5, 239.5, 0}, {640, 480}));
  EXPECT_EQ(field_of_view_problem({36000, 20000, 319.5, 239.5, 0}, {640, 480}), std::nullopt);
  EXPECT_TRUE(field_of_view_problem({37000, 20000, 319.5, 239.5, 0}, {640, 480}));
}

// k1 = 999 on a polynomial model squeezes the corner less than 10 times, but no lens has it.
TEST(DistortionCheck, PolynomialK1BeyondTenIsRefused) {
  const auto p = lens_problem(900, 900, 319.5, 239.5, {999, 0, 0, 0, 0});
  ASSERT_TRUE(p);
  EXPECT_EQ(*p,
            "'distortion_coefficients' k1 = 999 is beyond +-10 for a polynomial (plumb_bob) "
            "model: no real lens");
  EXPECT_EQ(lens_problem(900, 900, 319.5, 239.5, {9.5, 0, 0, 0, 0}), std::nullopt);
}

TEST(DistortionCheck, CoefficientsBeyondAnyLensAreNamed) {
  const auto p = lens_problem(650, 640, 319.5, 239.5, {1e30, 0, 0, 0, 0});
  ASSERT_TRUE(p);
  EXPECT_EQ(*p,
            "'distortion_coefficients' k1 = 1e+30 is beyond +-1000 (no real lens; a unit or "
            "file mix-up?)");
  const auto tangential = lens_problem(650, 640, 319.5, 239.5, {-0.2, 0, 0.5, 0});
  ASSERT_TRUE(tangential);
  EXPECT_NE(tangential->find("p1 = 0.5 is beyond +-0.1"), std::string::npos) << *tangential;
  std::vector<double> tilted(14, 0.0);
  tilted[13] = -0.8;
  const auto tilt = lens_problem(650, 640, 319.5, 239.5, tilted);
  ASSERT_TRUE(tilt);
  EXPECT_NE(tilt->find("ty = -0.8 is beyond +-0.5"), std::string::npos) << *tilt;
}

TEST(DistortionCheck, RadialModelMustGrowOutToTheImageCorners) {
  // k1 = -2: the radius turns back at 0.27, well inside the corner at 0.62.
  const auto fold = lens_problem(650, 640, 319.5, 239.5, {-2, 0, 0, 0, 0});
  ASSERT_TRUE(fold);
  EXPECT_NE(fold->find("(k1 -2): the distorted radius stops growing at 0.272"), std::string::npos)
      << *fold;
  // k1 = -0.2 is fine at 37 deg but folds back before the corners of a 90 deg view.
  EXPECT_TRUE(lens_problem(320, 320, 319.5, 239.5, {-0.2, 0, 0, 0}));
  const auto pole = lens_problem(650, 640, 319.5, 239.5, {-10, 0, 0, 0, 0, -10, 0, 0});
  ASSERT_TRUE(pole);
  EXPECT_NE(pole->find("(k1 -10, k4 -10): the rational model's denominator reaches 0"),
            std::string::npos)
      << *pole;
  // k1 = 1000 on a 200 px focal length: the corner's radius 16 times its undistorted one.
  const auto stretch = lens_problem(200, 200, 319.5, 239.5, {1000, 0, 0, 0});
  ASSERT_TRUE(stretch);
  EXPECT_NE(stretch->find("(k1 1000): the image corner is stretched 16"), std::string::npos)
      << *stretch;
}

TEST_F(CameraFile, UnusableDistortionNamesTheFileAndTheCoefficient) {
  std::string text = kOpenCvFile;
  text.replace(text.find("-0.21, 0.05"), 11, "1e30, 0.05");
  const std::string path = write("k1.yaml", text);
  EXPECT_EQ(error_of(path), "camera file " + path +
                                ": 'distortion_coefficients' k1 = 1e+30 is beyond +-1000 (no "
                                "real lens; a unit or file mix-up?)");
  text = kOpenCvFile;
  text.replace(text.find("-0.21, 0.05"), 11, "-2.0, 0.0");
  const std::string folded = error_of(write("fold.yaml", text));
  EXPECT_NE(folded.find("fold.yaml: 'distortion_coefficients' (k1 -2): the distorted radius stops"),
            std::string::npos)
      << folded;
}

// The model has no thin-prism or tilt terms: a file with them (12 or 14 values) is refused
// with a message that says so, after the bounds check has had its say.
TEST_F(CameraFile, ThinPrismAndTiltTermsAreRefused) {
  std::string text = kRosFile;
  const std::string five = "cols: 5\n  data: [0.1, -0.2, 0, 0, 0.03]";
  text.replace(text.find(five), five.size(),
               "cols: 14\n  data: [0.1, -0.2, 0, 0, 0.03, 0, 0, 0, 0.001, 0, 0, 0, 0, 0]");
  const std::string e = error_of(write("prism.yaml", text));
  EXPECT_NE(e.find("prism.yaml: 'distortion_coefficients' has 14 values: the thin-prism (s1..s4) "
                   "and tilt (tx, ty) terms are not supported, use 4, 5 or 8"),
            std::string::npos)
      << e;
}

// Random edits of OpenCV's and ROS's files (fixed seed): each is read to a model that passes
// every check or refused with a CameraFileError naming the file; never another exception.
TEST_F(CameraFile, MutatedFilesAreReadOrRefusedCleanly) {
  const std::string alphabet = "-+.0123456789e:{}[], \n#'\"!%abdmrs";
  std::mt19937 rng(11);
  int read = 0, refused = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const std::string text =
        vg::testing::mutate_text(trial % 2 ? kOpenCvFile : kRosFile, alphabet, rng);
    const std::string path = write("m.yaml", text);
    try {
      const CameraModel m = read_camera_file(path);
      ++read;
      EXPECT_GE(m.fx(), 1) << text;
      EXPECT_EQ(distortion_problem(m), std::nullopt) << text;
    } catch (const CameraFileError& e) {
      ++refused;
      EXPECT_EQ(std::string(e.what()).rfind("camera file " + path, 0), 0u) << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << "unexpected " << e.what() << " for:\n" << text;
    }
  }
  std::printf("mutated camera files: %d read, %d refused\n", read, refused);
  EXPECT_GT(read, 50);
  EXPECT_GT(refused, 50);
}

}  // namespace
}  // namespace vg::camera
