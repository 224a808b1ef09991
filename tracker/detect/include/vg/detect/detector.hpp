#pragma once
// The interface every target detector implements. Input: an 8-bit single-channel image
// (CV_8UC1, any row stride; convert other frames with to_grey8()). Anything else, or an empty
// image, gives status bad_input and no targets, never an exception or a crash.
#include <cstdint>
#include <string_view>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "vg/detect/detect_params.hpp"
#include "vg/detect/detections.hpp"

namespace vg::detect {

class Detector {
 public:
  explicit Detector(const DetectParams& params) : params_(params) {}
  virtual ~Detector() = default;
  Detector(const Detector&) = delete;
  Detector& operator=(const Detector&) = delete;

  // Searches the whole image.
  Detections detect(const cv::Mat& image);
  // Searches only `roi` (clipped to the image); coordinates stay full-image coordinates.
  Detections detect(const cv::Mat& image, const cv::Rect& roi);

  [[nodiscard]] const DetectParams& params() const noexcept { return params_; }
  void set_params(const DetectParams& params) { params_ = params; }
  [[nodiscard]] virtual std::string_view name() const = 0;

 protected:
  // Fills targets_ (all that pass the filters, raster order) for a valid image and area.
  virtual void find(const cv::Mat& image, const cv::Rect& area) = 0;
  // Counts a candidate that passes the area and border filters; true when it does (the
  // caller then appends it to targets_; keep_best() applies the max_targets cap).
  bool admit(int area, const cv::Rect& bbox, const cv::Rect& search) {
    if (!passes(area, bbox, search)) return false;
    ++found_;
    return true;
  }
  // The same when targets_ is written in place. (Inline: called for every component.)
  bool admit(int area, const cv::Rect& bbox, const cv::Rect& search, std::size_t /*kept*/) {
    return admit(area, bbox, search);
  }
  // The max_targets cap, applied to the candidates in targets_ before they are refined: keeps
  // the max_targets largest (then brightest, then first: the order the identification keeps
  // blobs in, since what a frame adds beside the LEDs is mostly smaller than them), in the
  // order they were found. `aux` (one entry per candidate, e.g. its component) is kept in step.
  void keep_best(std::vector<std::size_t>* aux = nullptr);
  // The area and border filters alone (admit() applies them too, then counts).
  [[nodiscard]] bool passes(int area, const cv::Rect& bbox, const cv::Rect& search) const {
    if (area < params_.min_area || area > params_.max_area) return false;
    return !params_.reject_border ||
           !(bbox.x <= search.x || bbox.y <= search.y ||
             bbox.x + bbox.width >= search.x + search.width ||
             bbox.y + bbox.height >= search.y + search.height);  // touches the area's edge
  }

  std::vector<Target> targets_;
  std::size_t found_{0};
  std::vector<std::uint32_t> order_;  // keep_best's work space, kept across frames

 private:
  DetectParams params_;
};

}  // namespace vg::detect
