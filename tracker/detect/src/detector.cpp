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

void Detector::keep_best(std::vector<std::size_t>* aux) {
  const std::size_t n = targets_.size(), cap = params_.max_targets;
  if (n <= cap) return;
  order_.resize(n);
  for (std::size_t i = 0; i < n; ++i) order_[i] = static_cast<std::uint32_t>(i);
  const auto better = [this](std::uint32_t a, std::uint32_t b) {
    const Target& x = targets_[a];
    const Target& y = targets_[b];
    if (x.area != y.area) return x.area > y.area;
    if (x.peak != y.peak) return x.peak > y.peak;
    return a < b;
  };
  const auto cut = order_.begin() + static_cast<std::ptrdiff_t>(cap);
  std::nth_element(order_.begin(), cut, order_.end(), better);
  std::sort(order_.begin(), cut);          // back in the order found
  for (std::size_t k = 0; k < cap; ++k) {  // order_[k] >= k: moving forward never overwrites
    targets_[k] = targets_[order_[k]];
    if (aux != nullptr) (*aux)[k] = (*aux)[order_[k]];
  }
  targets_.resize(cap);
}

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
