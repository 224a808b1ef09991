#pragma once
// Test fixtures drawn with OpenCV primitives (exact binary shapes, not a camera model; the
// camera-model accuracy tests in tests/detect/ use the synthetic camera).
#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "vg/detect/detect_params.hpp"
#include "vg/detect/detector.hpp"
#include "vg/detect/target.hpp"

namespace vg::detect::testing {

inline cv::Mat blank(int w = 64, int h = 48, int value = 10) {
  return cv::Mat(h, w, CV_8UC1, cv::Scalar(value));
}

inline void box(cv::Mat& img, int x, int y, int w, int h, int value = 200) {
  cv::rectangle(img, cv::Rect(x, y, w, h), cv::Scalar(value), cv::FILLED);
}

// Threshold 100 (between blank() and box()), the detector's own centres (no refinement).
inline DetectParams unrefined_params() {
  DetectParams p;
  p.threshold = 100;
  p.refinement = Refinement::none;
  return p;
}

// Every field of a target at once (centres exactly: the shapes are exact).
inline void expect_target(const Target& t, cv::Point2d centre, int area, const cv::Rect& bbox,
                          int peak) {
  EXPECT_DOUBLE_EQ(t.centre.x, centre.x);
  EXPECT_DOUBLE_EQ(t.centre.y, centre.y);
  EXPECT_EQ(t.area, area);
  EXPECT_EQ(t.bbox, bbox);
  EXPECT_EQ(t.peak, peak);
}

// Two rectangles on a dark frame, one with a brighter pixel: what every detector must report
// with the unrefined centres (binary centroid = Red-Blue junction for a rectangle).
inline void expect_rectangle_targets(Detector& det) {
  cv::Mat img = blank();
  box(img, 5, 6, 4, 3);    // centre (6.5, 7)
  box(img, 30, 20, 7, 8);  // centre (33, 23.5): a half pixel on y
  img.at<std::uint8_t>(22, 31) = 250;
  const Detections d = det.detect(img);
  ASSERT_TRUE(d.ok());
  ASSERT_EQ(d.targets.size(), 2u);
  expect_target(d.targets[0], {6.5, 7.0}, 12, cv::Rect(5, 6, 4, 3), 200);
  expect_target(d.targets[1], {33.0, 23.5}, 56, cv::Rect(30, 20, 7, 8), 250);
}

}  // namespace vg::detect::testing
