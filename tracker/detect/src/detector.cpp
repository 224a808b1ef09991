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

bool touches_edge(const cv::Rect& box, const cv::Rect& area) {
  return box.x <= area.x || box.y <= area.y || box.x + box.width >= area.x + area.width ||
         box.y + box.height >= area.y + area.height;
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

bool Detector::passes(int area, const cv::Rect& bbox, const cv::Rect& search) const {
  if (area < params_.min_area || area > params_.max_area) return false;
  return !params_.reject_border || !touches_edge(bbox, search);
}

bool Detector::admit(int area, const cv::Rect& bbox, const cv::Rect& search, std::size_t kept) {
  if (!passes(area, bbox, search)) return false;
  ++found_;
  return kept < params_.max_targets;
}

}  // namespace vg::detect
