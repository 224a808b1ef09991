#include "vg/detect/red_blue_detector.hpp"

#include <cmath>
#include <map>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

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

// The thesis's definition pixel by pixel, as the reference: pixel (x, y) is a junction when
// the bright run of row y through it is centred within half a pixel of x (red) and the bright
// run of column x through it within half a pixel of y (blue). A component is a Red-Blue
// target when it holds a junction; the reported (unrefined) centre must be one of its
// junctions. Noise of several densities makes ragged components, long runs and holes.
TEST(RedBlueDetector, TargetsAreTheComponentsWithAJunctionPixelByPixel) {
  cv::RNG rng(11);
  int compared = 0;
  for (int frame = 0; frame < 12; ++frame) {
    cv::Mat img(90, 150, CV_8UC1);
    rng.fill(img, cv::RNG::UNIFORM, 0, 256);
    if (frame % 3 == 0) cv::GaussianBlur(img, img, cv::Size(5, 5), 1.5);
    for (int k = 0; k < 6; ++k) {
      cv::circle(img, cv::Point(rng.uniform(0, 150), rng.uniform(0, 90)), rng.uniform(1, 20),
                 cv::Scalar(rng.uniform(150, 256)), rng.uniform(0, 2) == 0 ? cv::FILLED : 2);
    }
    const int t = frame % 3 == 0 ? 128 : 90 + 15 * (frame % 4);
    const cv::Rect area =
        frame % 2 == 0 ? cv::Rect(0, 0, img.cols, img.rows) : cv::Rect(7, 5, 131, 77);
    const cv::Mat bright = img(area) > t;
    cv::Mat labels;
    cv::Mat stats;
    cv::Mat centroids;
    const int n = cv::connectedComponentsWithStats(bright, labels, stats, centroids, 8, CV_32S);
    // Junctions (twice their centre) of each component, by the definition above.
    std::map<int, std::set<std::pair<int, int>>> junctions;
    const auto on = [&](int x, int y) {
      return x >= 0 && y >= 0 && x < bright.cols && y < bright.rows &&
             bright.at<std::uint8_t>(y, x);
    };
    for (int y = 0; y < bright.rows; ++y) {
      for (int x = 0; x < bright.cols; ++x) {
        if (!on(x, y)) continue;
        int x0 = x, x1 = x, y0 = y, y1 = y;
        while (on(x0 - 1, y)) --x0;
        while (on(x1 + 1, y)) ++x1;
        while (on(x, y0 - 1)) --y0;
        while (on(x, y1 + 1)) ++y1;
        const int red2 = x0 + x1 + 2 * area.x;
        const int blue2 = y0 + y1 + 2 * area.y;
        const int px2 = 2 * (x + area.x);
        const int py2 = 2 * (y + area.y);
        if (std::abs(red2 - px2) <= 1 && std::abs(blue2 - py2) <= 1) {
          junctions[labels.at<int>(y, x)].insert({red2, blue2});
        }
      }
    }
    DetectParams p = unrefined_params();
    p.threshold = t;
    p.min_area = 2;
    RedBlueDetector det(p);
    const Detections d = det.detect(img, area);
    ASSERT_TRUE(d.ok());
    // The expected targets by box and area (OpenCV numbers components in its own order).
    std::map<std::pair<std::tuple<int, int, int, int>, int>, int> expected;
    for (int label = 1; label < n; ++label) {
      const int a = stats.at<int>(label, cv::CC_STAT_AREA);
      if (a < p.min_area || junctions[label].empty()) continue;
      expected[{{stats.at<int>(label, cv::CC_STAT_LEFT) + area.x,
                 stats.at<int>(label, cv::CC_STAT_TOP) + area.y,
                 stats.at<int>(label, cv::CC_STAT_WIDTH), stats.at<int>(label, cv::CC_STAT_HEIGHT)},
                a}] = label;
    }
    EXPECT_EQ(d.targets.size(), expected.size()) << "frame " << frame;
    for (const Target& got : d.targets) {
      const auto it =
          expected.find({{got.bbox.x, got.bbox.y, got.bbox.width, got.bbox.height}, got.area});
      ASSERT_NE(it, expected.end()) << "frame " << frame << ": no such component " << got.bbox;
      const std::pair<int, int> centre2(static_cast<int>(std::lround(2 * got.centre.x)),
                                        static_cast<int>(std::lround(2 * got.centre.y)));
      EXPECT_EQ(junctions[it->second].count(centre2), 1u)
          << "frame " << frame << ": " << got.centre << " is not a junction of its component";
      ++compared;
    }
  }
  EXPECT_GT(compared, 200);
}

}  // namespace
}  // namespace vg::detect
