#include "vg/detect/blob_detector.hpp"

#include <set>
#include <tuple>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "draw.hpp"

namespace vg::detect {
namespace {

using testing::blank;
using testing::box;
using testing::expect_rectangle_targets;
using testing::unrefined_params;

TEST(BlobDetector, ReportsCentroidAreaBoxAndPeakOfRectangles) {
  BlobDetector det(unrefined_params());
  expect_rectangle_targets(det);
}

TEST(BlobDetector, DiagonalNeighboursJoinOnlyWithEightConnectivity) {
  cv::Mat img = blank();
  box(img, 10, 10, 3, 3);
  box(img, 13, 13, 3, 3);  // touches the first at one corner
  DetectParams p = unrefined_params();
  p.connectivity = Connectivity::eight;
  BlobDetector eight(p);
  EXPECT_EQ(eight.detect(img).targets.size(), 1u);
  p.connectivity = Connectivity::four;
  BlobDetector four(p);
  EXPECT_EQ(four.detect(img).targets.size(), 2u);
}

TEST(BlobDetector, JoinsUShapesThatMeetBelow) {
  cv::Mat img = blank();
  box(img, 10, 10, 2, 10);  // left arm
  box(img, 20, 10, 2, 10);  // right arm
  box(img, 10, 20, 12, 2);  // the bottom joins them
  BlobDetector det(unrefined_params());
  const Detections d = det.detect(img);
  ASSERT_EQ(d.targets.size(), 1u);
  EXPECT_EQ(d.targets[0].area, 20 + 20 + 24);
  EXPECT_EQ(d.targets[0].bbox, cv::Rect(10, 10, 12, 12));
}

TEST(BlobDetector, AreaFiltersBorderRejectionAndRoi) {
  cv::Mat img = blank();
  box(img, 0, 0, 3, 3);    // touches the image border
  box(img, 20, 20, 1, 1);  // single pixel
  box(img, 40, 30, 5, 5);
  DetectParams p = unrefined_params();
  p.min_area = 2;
  BlobDetector det(p);
  EXPECT_EQ(det.detect(img).targets.size(), 2u);
  p.reject_border = true;
  det.set_params(p);
  const Detections d = det.detect(img);
  ASSERT_EQ(d.targets.size(), 1u);
  EXPECT_EQ(d.targets[0].area, 25);
  // In a window the coordinates stay full-image coordinates.
  const Detections w = det.detect(img, cv::Rect(35, 25, 15, 15));
  ASSERT_EQ(w.targets.size(), 1u);
  EXPECT_DOUBLE_EQ(w.targets[0].centre.x, 42.0);
  EXPECT_DOUBLE_EQ(w.targets[0].centre.y, 32.0);
}

TEST(BlobDetector, WeightedRefinementFollowsTheIntensity) {
  cv::Mat img = blank(40, 40, 0);
  // A 2x1 target whose right pixel is three times as bright: the weighted centre is at
  // x = 10 + 3/4 once the background (0) is subtracted.
  img.at<std::uint8_t>(20, 10) = 60;
  img.at<std::uint8_t>(20, 11) = 180;
  DetectParams p;
  p.threshold = 30;
  p.background = 0;
  BlobDetector det(p);
  const Detections d = det.detect(img);
  ASSERT_EQ(d.targets.size(), 1u);
  EXPECT_NEAR(d.targets[0].centre.x, 10.75, 1e-12);
  EXPECT_NEAR(d.targets[0].centre.y, 20.0, 1e-12);
}

TEST(BlobDetector, AgreesWithOpenCvConnectedComponentsOnNoise) {
  cv::Mat img(120, 150, CV_8UC1);
  cv::RNG rng(11);
  rng.fill(img, cv::RNG::UNIFORM, 0, 256);
  for (const auto conn : {Connectivity::four, Connectivity::eight}) {
    DetectParams p = unrefined_params();
    p.threshold = 150;  // ~40 % bright: large, tangled components
    p.connectivity = conn;
    p.max_targets = 100000;
    BlobDetector det(p);
    const Detections d = det.detect(img);
    cv::Mat labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(img > 150, labels, stats, centroids,
                                                   static_cast<int>(conn), CV_32S);
    ASSERT_EQ(static_cast<int>(d.targets.size()), n - 1);  // label 0 is the background
    std::multiset<std::tuple<int, int, int, int, int>> ours, theirs;
    for (const Target& t : d.targets) {
      ours.emplace(t.area, t.bbox.x, t.bbox.y, t.bbox.width, t.bbox.height);
    }
    for (int l = 1; l < n; ++l) {
      theirs.emplace(stats.at<int>(l, cv::CC_STAT_AREA), stats.at<int>(l, cv::CC_STAT_LEFT),
                     stats.at<int>(l, cv::CC_STAT_TOP), stats.at<int>(l, cv::CC_STAT_WIDTH),
                     stats.at<int>(l, cv::CC_STAT_HEIGHT));
    }
    EXPECT_EQ(ours, theirs) << "connectivity " << static_cast<int>(conn);
  }
}

TEST(BlobDetector, CapsTheTargetCountAndReportsIt) {
  cv::Mat img = blank(200, 200, 0);
  for (int y = 1; y < 200; y += 3) {
    for (int x = 1; x < 200; x += 3) img.at<std::uint8_t>(y, x) = 255;
  }
  DetectParams p = unrefined_params();
  p.max_targets = 100;
  BlobDetector det(p);
  const Detections d = det.detect(img);
  EXPECT_EQ(d.targets.size(), 100u);
  EXPECT_EQ(d.found, 67u * 67u);
  EXPECT_TRUE(d.capped);
}

}  // namespace
}  // namespace vg::detect
