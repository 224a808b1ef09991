#include "vg/calib/calibrator.hpp"

#include <gtest/gtest.h>

#include "board_renderer.hpp"

namespace vg::calib {
namespace {

camera::CameraModel truth() {
  return camera::CameraModel({620, 612, 322.5, 236.0}, {640, 480}, {-0.2, 0, 0, 0, 0});
}

struct View {
  cv::Vec3d centre;
  double rx, ry, rz;
};

// Few views, spread over the image and tilted both ways: Zhang needs non-parallel planes.
const View kViews[] = {
    {{0.0, 0.0, 0.55}, 0, 0, 0},      {{-0.10, -0.07, 0.6}, 25, -20, 5},
    {{0.11, -0.07, 0.6}, 20, 25, -8}, {{-0.10, 0.07, 0.6}, -25, -20, 10},
    {{0.11, 0.07, 0.6}, -20, 25, -5}, {{0.0, 0.0, 0.7}, 0, 35, 90},
    {{0.0, 0.0, 0.7}, 35, 0, 30},
};

TEST(Calibrator, RecoversKnownIntrinsicsFromSyntheticRenders) {
  const camera::CameraModel camera = truth();
  const BoardSpec board{BoardKind::Chessboard, 9, 6, 0.03};
  Calibrator calibrator(board);
  int n = 0;
  for (const auto& v : kViews) {
    cv::Vec3d rvec, tvec;
    testing::board_pose(board, v.centre, v.rx, v.ry, v.rz, rvec, tvec);
    const cv::Mat img = testing::render_chessboard(camera, board, rvec, tvec);
    EXPECT_TRUE(calibrator.add_view(img, "view" + std::to_string(n++))) << "view " << n - 1;
  }
  ASSERT_GE(calibrator.views(), 6u);
  const CalibrationResult r = calibrator.calibrate();
  EXPECT_NEAR(r.model.fx(), camera.fx(), 0.005 * camera.fx());
  EXPECT_NEAR(r.model.fy(), camera.fy(), 0.005 * camera.fy());
  ASSERT_GE(r.model.distortion().size(), 1u);
  EXPECT_NEAR(r.model.distortion()[0], -0.2, 0.02);
  EXPECT_NEAR(r.model.cx(), camera.cx(), 3.0);
  EXPECT_NEAR(r.model.cy(), camera.cy(), 3.0);
  EXPECT_LT(r.rms_px, 0.3);
  EXPECT_EQ(r.per_view_rms_px.size(), calibrator.views());
  EXPECT_EQ(r.model.width(), 640);
  RecordProperty("fx", std::to_string(r.model.fx()));
  std::printf("recovered fx %.2f fy %.2f cx %.2f cy %.2f k1 %.4f rms %.3f px\n", r.model.fx(),
              r.model.fy(), r.model.cx(), r.model.cy(), r.model.distortion()[0], r.rms_px);
}

TEST(Calibrator, ImageWithoutBoardIsNotUsed) {
  Calibrator calibrator(BoardSpec{});
  EXPECT_FALSE(calibrator.add_view(cv::Mat(480, 640, CV_8UC1, cv::Scalar(128)), "blank"));
  EXPECT_EQ(calibrator.views(), 0u);
}

TEST(Calibrator, TooFewViewsIsAClearError) {
  Calibrator calibrator(BoardSpec{});
  try {
    calibrator.calibrate();
    FAIL();
  } catch (const CalibrationError& e) {
    EXPECT_NE(std::string(e.what()).find("at least 3 views"), std::string::npos);
  }
}

TEST(Calibrator, ImagesOfDifferentSizesAreRefused) {
  Calibrator calibrator(BoardSpec{});
  calibrator.add_view(cv::Mat(480, 640, CV_8UC1, cv::Scalar(0)), "a");
  EXPECT_THROW(calibrator.add_view(cv::Mat(240, 320, CV_8UC1, cv::Scalar(0)), "b"),
               CalibrationError);
}

}  // namespace
}  // namespace vg::calib
