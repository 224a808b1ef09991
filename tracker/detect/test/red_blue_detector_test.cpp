#include "vg/detect/red_blue_detector.hpp"

#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "draw.hpp"

namespace vg::detect {
namespace {

using testing::blank;
using testing::box;
using testing::expect_rectangle_targets;
using testing::unrefined_params;

TEST(RedBlueDetector, FindsRectangleCentresOnHalfPixels) {
  RedBlueDetector det(unrefined_params());
  expect_rectangle_targets(det);
}

TEST(RedBlueDetector, OneTargetPerDiscAtManySubPixelCentres) {
  RedBlueDetector det(unrefined_params());
  for (int i = 0; i < 16; ++i) {
    const double cx = 20.0 + i / 16.0;
    const double cy = 24.0 + ((i * 5) % 16) / 16.0;
    for (const int radius_px : {1, 2, 3, 5, 8}) {
      cv::Mat img = blank();
      constexpr int kShift = 4;  // cv::circle takes fixed-point centres
      cv::circle(img, cv::Point(static_cast<int>(cx * 16), static_cast<int>(cy * 16)),
                 radius_px * 16, cv::Scalar(220), cv::FILLED, cv::LINE_8, kShift);
      const Detections d = det.detect(img);
      ASSERT_EQ(d.targets.size(), 1u) << "radius " << radius_px << " at " << cx << "," << cy;
      // Within half a pixel of the drawn shape's own centroid (cv::circle rounds the shape,
      // so the nominal centre is not the shape's centre), plus a quarter pixel of slack for
      // asymmetric small rasters.
      const cv::Moments m = cv::moments(img > 100, true);
      EXPECT_LE(std::abs(d.targets[0].centre.x - m.m10 / m.m00), 0.75) << radius_px;
      EXPECT_LE(std::abs(d.targets[0].centre.y - m.m01 / m.m00), 0.75) << radius_px;
      EXPECT_EQ(d.targets[0].area, cv::countNonZero(img > 100));
    }
  }
}

TEST(RedBlueDetector, BinaryRefinementIsTheCentroidOfTheTargetPixels) {
  cv::Mat img = blank();
  cv::circle(img, cv::Point(20 * 16 + 5, 21 * 16 + 11), 5 * 16, cv::Scalar(220), cv::FILLED,
             cv::LINE_8, 4);
  DetectParams p = unrefined_params();
  p.refinement = Refinement::binary;
  RedBlueDetector det(p);
  const Detections d = det.detect(img);
  ASSERT_EQ(d.targets.size(), 1u);
  const cv::Moments m = cv::moments(img > 100, true);
  EXPECT_NEAR(d.targets[0].centre.x, m.m10 / m.m00, 1e-9);
  EXPECT_NEAR(d.targets[0].centre.y, m.m01 / m.m00, 1e-9);
}

TEST(RedBlueDetector, CountsEveryTargetOfAGrid) {
  cv::Mat img = blank(640, 480, 5);
  int drawn = 0;
  for (int y = 20; y < 480; y += 40) {
    for (int x = 20; x < 640; x += 40) {
      cv::circle(img, cv::Point(x, y), 4, cv::Scalar(240), cv::FILLED);
      ++drawn;
    }
  }
  RedBlueDetector det(unrefined_params());
  const Detections d = det.detect(img);
  EXPECT_EQ(static_cast<int>(d.targets.size()), drawn);
}

}  // namespace
}  // namespace vg::detect
