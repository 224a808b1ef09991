#pragma once
// Connected-components blob detector: bright runs of each row joined by union-find with the
// overlapping runs of the row above (4- or 8-connectivity). Returns every component's
// centroid (binary, or refined by intensity), area, box and peak.
#include <cstdint>
#include <vector>

#include "vg/detect/detector.hpp"
#include "vg/detect/run_image.hpp"

namespace vg::detect {

class BlobDetector final : public Detector {
 public:
  explicit BlobDetector(const DetectParams& params = {});
  [[nodiscard]] std::string_view name() const override { return "blob"; }

 private:
  void find(const cv::Mat& image, const cv::Rect& area) override;

  struct Blob {
    std::int64_t sum_x2{0};  // sum over pixels of 2x (integer run centres)
    std::int64_t sum_y{0};
    int area{0};
    int x0{0}, y0{0}, x1{0}, y1{0};
  };
  std::vector<int> parent_;
  std::vector<int> label_;
  std::vector<Blob> blobs_;
  std::vector<std::uint8_t> peaks_;
  RunImage runs_;
};

}  // namespace vg::detect
