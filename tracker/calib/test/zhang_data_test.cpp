// Real camera data: Zhang's five views with measured corners (../shared/data/zhang/README.md).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <opencv2/imgcodecs.hpp>

#include "vg/calib/calibrator.hpp"
#include "vg/calib/pattern_views.hpp"
#include "vg/camera/distortion_check.hpp"
#include "vg/detect/blob_detector.hpp"
#include "vg/detect/preprocess.hpp"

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

// The corners of each square, four by four in the file, and their centre: the intersection of
// the diagonals (in the model plane, and in the image for the measured corners).
std::vector<cv::Point2f> square_centres(const std::vector<cv::Point2f>& corners) {
  std::vector<cv::Point2f> out;
  for (std::size_t i = 0; i + 3 < corners.size(); i += 4) {
    const cv::Point2f a = corners[i], b = corners[i + 1], c = corners[i + 2], d = corners[i + 3];
    const cv::Point2f r = c - a, q = d - b;
    const float t = ((b - a).x * q.y - (b - a).y * q.x) / (r.x * q.y - r.y * q.x);
    out.push_back(a + t * r);
  }
  return out;
}

// The self-calibration's fit (calibrate_from_views, the same as vg-calibrate --from-record) on
// real images: Zhang's board as the planar pattern, its 64 squares' centres as the "LEDs",
// found by the project's detector in the inverted images (docs/detect.md, Zhang's data). Each
// detected square is named by the nearest measured square centre of dataN.txt: identification
// of a 64-square board is not what this checks; the centres are the detector's.
TEST(ZhangData, SelfCalibrationOnTheDetectedSquareCentres) {
  const char* shared = std::getenv("VG_SHARED_DIR");
  const std::filesystem::path dir = std::filesystem::path(shared ? shared : "") / "data" / "zhang";
  if (!shared || !std::filesystem::exists(dir / "Model.txt"))
    GTEST_SKIP() << "Zhang data not found (VG_SHARED_DIR/data/zhang): skipping real-data check";
  const auto model = square_centres(read_points(dir / "Model.txt"));
  ASSERT_EQ(model.size(), 64u);
  std::vector<PatternView> views;
  for (int i = 1; i <= 5; ++i) {
    const cv::Mat grey =
        cv::imread((dir / ("CalibIm" + std::to_string(i) + ".png")).string(), cv::IMREAD_GRAYSCALE);
    ASSERT_FALSE(grey.empty());
    cv::Mat inverted;
    detect::invert(grey, inverted);
    detect::DetectParams p;  // as tests/detect/zhang_test.cpp: the board's squares
    p.threshold = detect::otsu_threshold(inverted);
    p.min_area = 200;
    p.max_area = 4000;
    p.reject_border = true;
    p.refinement = detect::Refinement::binary;
    detect::BlobDetector detector(p);  // owns the targets Detections points to
    const detect::Detections found = detector.detect(inverted);
    const auto measured = square_centres(read_points(dir / ("data" + std::to_string(i) + ".txt")));
    PatternView v;
    v.frame = i;
    for (std::size_t k = 0; k < measured.size(); ++k) {
      const detect::Target* best = nullptr;
      for (const auto& t : found.targets)
        if (cv::norm(cv::Point2f(t.centre) - measured[k]) < 5.0f &&
            (!best || cv::norm(cv::Point2f(t.centre) - measured[k]) <
                          cv::norm(cv::Point2f(best->centre) - measured[k])))
          best = &t;
      if (!best) continue;
      v.led.push_back(static_cast<int>(k));
      v.object_m.emplace_back(model[k].x * 0.0254f, model[k].y * 0.0254f, 0.f);
      v.image_px.emplace_back(best->centre);
    }
    EXPECT_EQ(v.image_px.size(), 64u) << "CalibIm" << i;
    views.push_back(std::move(v));
  }
  CalibrationOptions options;
  options.zero_tangential = true;
  const PatternCalibration c = calibrate_from_views(views, {640, 480}, options, 3);
  const auto& m = c.result.model;
  std::printf(
      "Zhang's squares, self-calibration: fx %.2f fy %.2f u0 %.2f v0 %.2f k1 %.4f k2 %.4f "
      "rms %.3f px, %zu views (%zu dropped); published 832.50 832.53 303.96 206.59 "
      "-0.2286 0.1904\n",
      m.fx(), m.fy(), m.cx(), m.cy(), m.distortion()[0], m.distortion()[1], c.result.rms_px,
      c.views_used, c.views_dropped);
  EXPECT_NEAR(m.fx() / 832.5, 1.0, 0.005);
  EXPECT_NEAR(m.fy() / 832.53, 1.0, 0.005);
  EXPECT_NEAR(m.cx(), 303.959, 2.0);
  EXPECT_NEAR(m.cy(), 206.585, 2.0);
  EXPECT_NEAR(m.distortion()[0], -0.228601, 0.01);
}

}  // namespace
}  // namespace vg::calib
