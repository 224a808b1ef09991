// vg-calibrate on a folder of rendered chessboard images of a camera with known intrinsics,
// then vg-tracker reading the camera file it wrote.
#include <gtest/gtest.h>

#include <filesystem>

#include <opencv2/imgcodecs.hpp>

#include "board_renderer.hpp"
#include "run_command.hpp"
#include "vg/camera/camera_file.hpp"
#include "vg/camera/distortion_check.hpp"

namespace vg::app {
namespace {

using testing::quote;

// A 640x480 pinhole camera with radial distortion k1 (fx = fy = f, centred).
camera::CameraModel camera_640x480(double f, double k1) {
  return camera::CameraModel({f, f, 320, 240}, {640, 480}, {k1, 0, 0, 0, 0});
}

// One rendered 9x6 (25 mm) chessboard per pose {x, y, z (m), rx, ry, rz (deg)}, written to
// dir/shots/view<N>.png.
template <std::size_t N>
void write_board_views(const camera::CameraModel& camera, const double (&poses)[N][6],
                       const std::filesystem::path& dir) {
  const calib::BoardSpec board{calib::BoardKind::Chessboard, 9, 6, 0.025};
  std::filesystem::remove_all(dir);  // a folder an earlier process of this PID left
  std::filesystem::create_directories(dir / "shots");
  for (std::size_t n = 0; n < N; ++n) {
    const auto& v = poses[n];
    cv::Vec3d rvec, tvec;
    calib::testing::board_pose(board, {v[0], v[1], v[2]}, v[3], v[4], v[5], rvec, tvec);
    cv::imwrite((dir / "shots" / ("view" + std::to_string(n) + ".png")).string(),
                calib::testing::render_chessboard(camera, board, rvec, tvec));
  }
}

TEST(CalibrateE2E, FolderOfBoardImagesToCameraFileToTracker) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("vg-calib-e2e-" + std::to_string(::getpid()));
  const double views[][6] = {{0, 0, 0.5, 0, 0, 0},           {-0.09, -0.06, 0.5, 25, -20, 5},
                             {0.09, -0.06, 0.5, 20, 25, -8}, {-0.09, 0.06, 0.5, -25, -20, 10},
                             {0.09, 0.06, 0.5, -20, 25, -5}, {0, 0, 0.6, 0, 35, 90}};
  write_board_views(camera_640x480(600, -0.2), views, dir);
  cv::imwrite((dir / "shots" / "zz-blank.png").string(),
              cv::Mat(480, 640, CV_8UC1, cv::Scalar(90)));
  const auto cam = dir / "camera.yaml";
  const auto r = testing::run_command(
      std::string(VG_CALIBRATE_EXE) + " --images " + quote((dir / "shots").string()) +
          " --cols 9 --rows 6 --pitch-mm 25 -o " + quote(cam.string()),
      dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("RMS reprojection error"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("zz-blank.png: no board, skipped"), std::string::npos) << r.err;
  const camera::CameraModel m = camera::read_camera_file(cam.string());
  EXPECT_NEAR(m.fx(), 600, 3.0);
  EXPECT_NEAR(m.fy(), 600, 3.0);
  EXPECT_NEAR(m.distortion()[0], -0.2, 0.02);

  // The same camera file drives the tracker (640x480 synthetic frames).
  const auto t = testing::run_command(
      std::string(VG_TRACKER_EXE) +
          " --mode mouse4d --source 'synthetic:mouse4d-static?frames=5&fps=0'" +
          " --no-dds --quiet --camera " + quote(cam.string()),
      dir);
  EXPECT_EQ(t.code, 0) << t.err;

  // Too few boards: calibration fails with its own exit code, no file written.
  std::filesystem::remove_all(dir / "shots");
  std::filesystem::create_directories(dir / "shots");
  cv::imwrite((dir / "shots" / "blank.png").string(), cv::Mat(480, 640, CV_8UC1, cv::Scalar(90)));
  const auto bad = testing::run_command(std::string(VG_CALIBRATE_EXE) + " --images " +
                                            quote((dir / "shots").string()) + " -o " +
                                            quote((dir / "none.yaml").string()),
                                        dir);
  EXPECT_EQ(bad.code, 4) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "none.yaml"));
  std::filesystem::remove_all(dir);
}

TEST(CalibrateE2E, AFitThatIsNoUsableLensIsRefusedAndNothingWritten) {
  // A 90 degree lens (fx = fy = 320 px at 640x480) with barrel distortion k1 = -0.2: its
  // radial model r (1 - 0.2 r^2) stops growing at r = 1.29 (distorted radius 0.86, normalised)
  // while the image corner is at 1.25, so rays beyond fold back inside the picture. Boards in
  // the part of the view it images well fit that lens closely, and that fit is one vg-tracker
  // would refuse ('distortion_coefficients' ... stops growing ... inside the image corner's):
  // vg-calibrate must refuse it too, exit 4, and write nothing.
  const auto dir =
      std::filesystem::temp_directory_path() / ("vg-calib-e2e-fold-" + std::to_string(::getpid()));
  const camera::CameraModel wide = camera_640x480(320, -0.2);
  ASSERT_TRUE(camera::distortion_problem(wide));  // the lens itself fails the check
  const double views[][6] = {{0, 0, 0.3, 0, 0, 0},           {-0.12, -0.08, 0.3, 25, -20, 5},
                             {0.12, -0.08, 0.3, 20, 25, -8}, {-0.12, 0.08, 0.3, -25, -20, 10},
                             {0.12, 0.08, 0.3, -20, 25, -5}, {0, 0, 0.35, 0, 35, 90},
                             {-0.16, 0, 0.3, 0, -30, 0},     {0.16, 0, 0.3, 0, 30, 0}};
  write_board_views(wide, views, dir);
  const auto cam = dir / "camera.yaml";
  const auto r = testing::run_command(
      std::string(VG_CALIBRATE_EXE) + " --images " + quote((dir / "shots").string()) +
          " --cols 9 --rows 6 --pitch-mm 25 -o " + quote(cam.string()),
      dir);
  EXPECT_EQ(r.code, 4) << r.out << r.err;
  EXPECT_NE(r.err.find("vg-calibrate: the fit is no real lens, nothing written: "
                       "'distortion_coefficients' (k1 -0.19"),
            std::string::npos)
      << r.out << r.err;
  // The fitted lens folds back where the true one does (0.86), well inside the corner (1.25).
  EXPECT_NE(r.err.find("the distorted radius stops growing at 0.8"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("inside the image corner's 1.2"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("RMS reprojection error"), std::string::npos) << r.out;  // it did fit
  EXPECT_FALSE(std::filesystem::exists(cam));
  // Nor a temporary file left beside it.
  for (const auto& e : std::filesystem::directory_iterator(dir))
    EXPECT_TRUE(e.path().filename() == "shots" ||
                e.path().filename().string().rfind("cmd.", 0) == 0)
        << e.path();
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace vg::app
