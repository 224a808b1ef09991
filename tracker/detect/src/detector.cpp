#include "vg/detect/detector.hpp"

#include <algorithm>

namespace vg::detect {
namespace {

Detections refuse(std::string_view why) {
  Detections d;
  d.status = DetectStatus::bad_input;
  d.message = why;
  return d;
}

}  // namespace

Detections Detector::detect(const cv::Mat& image) {
  return detect(image, cv::Rect(0, 0, image.cols, image.rows));
}

Detections Detector::detect(const cv::Mat& image, const cv::Rect& roi) {
  targets_.clear();
  found_ = 0;
  if (image.empty() || image.dims != 2) return refuse("empty image");
  if (image.type() != CV_8UC1) {
    return refuse(
        "not an 8-bit single-channel (CV_8UC1) image; convert it with vg::detect::to_grey8()");
  }
  const cv::Rect area = roi & cv::Rect(0, 0, image.cols, image.rows);
  if (area.empty()) return refuse("search area does not overlap the image");
  targets_.reserve(std::min<std::size_t>(params_.max_targets, 4096));
  find(image, area);
  Detections d;
  d.targets = targets_;
  d.found = found_;
  d.capped = found_ > targets_.size();
  return d;
}

}  // namespace vg::detect
