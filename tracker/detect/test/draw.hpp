#pragma once
// Test fixtures drawn with OpenCV primitives (exact binary shapes, not a camera model; the
// camera-model accuracy tests in tests/detect/ use the synthetic camera).
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace vg::detect::testing {

inline cv::Mat blank(int w = 64, int h = 48, int value = 10) {
  return cv::Mat(h, w, CV_8UC1, cv::Scalar(value));
}

inline void box(cv::Mat& img, int x, int y, int w, int h, int value = 200) {
  cv::rectangle(img, cv::Rect(x, y, w, h), cv::Scalar(value), cv::FILLED);
}

}  // namespace vg::detect::testing
