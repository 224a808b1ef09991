// Real camera data: Zhang's five views with measured corners (../shared/data/zhang/README.md).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "vg/calib/calibrator.hpp"
#include "vg/camera/distortion_check.hpp"

namespace vg::calib {
namespace {

std::vector<cv::Point2f> read_points(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<cv::Point2f> points;
  double x = 0, y = 0;
  while (in >> x >> y) points.emplace_back(static_cast<float>(x), static_cast<float>(y));
  return points;
}

TEST(ZhangData, OpenCvCalibrationMatchesThePublishedIntrinsics) {
  const char* shared = std::getenv("VG_SHARED_DIR");
  const std::filesystem::path dir = std::filesystem::path(shared ? shared : "") / "data" / "zhang";
  if (!shared || !std::filesystem::exists(dir / "Model.txt"))
    GTEST_SKIP() << "Zhang data not found (VG_SHARED_DIR/data/zhang): skipping real-data check";
  std::vector<cv::Point3f> model;
  for (const auto& p : read_points(dir / "Model.txt"))
    model.emplace_back(p.x * 0.0254f, p.y * 0.0254f, 0.f);  // inches -> metres
  ASSERT_EQ(model.size(), 256u);
  std::vector<std::vector<cv::Point3f>> object;
  std::vector<std::vector<cv::Point2f>> image;
  for (int i = 1; i <= 5; ++i) {
    image.push_back(read_points(dir / ("data" + std::to_string(i) + ".txt")));
    ASSERT_EQ(image.back().size(), 256u);
    object.push_back(model);
  }
  // Zhang's model: k1, k2, no tangential terms.
  CalibrationOptions options;
  options.zero_tangential = true;
  const CalibrationResult r = calibrate_from_points(object, image, {640, 480}, options);
  std::printf("Zhang data: fx %.2f fy %.2f u0 %.2f v0 %.2f k1 %.4f k2 %.4f rms %.3f px\n",
              r.model.fx(), r.model.fy(), r.model.cx(), r.model.cy(), r.model.distortion()[0],
              r.model.distortion()[1], r.rms_px);
  EXPECT_NEAR(r.model.fx(), 832.5, 0.01 * 832.5);
  EXPECT_NEAR(r.model.fy(), 832.53, 0.01 * 832.53);
  EXPECT_NEAR(r.model.cx(), 303.959, 3.0);
  EXPECT_NEAR(r.model.cy(), 206.585, 3.0);
  EXPECT_NEAR(r.model.distortion()[0], -0.228601, 0.02);
  EXPECT_LT(r.rms_px, 0.5);  // README: the published values reproduce the data to ~0.34 px
  // A real lens as OpenCV fits it passes the camera file's distortion checks.
  EXPECT_EQ(distortion_problem(r.model), std::nullopt);
}

}  // namespace
}  // namespace vg::calib
