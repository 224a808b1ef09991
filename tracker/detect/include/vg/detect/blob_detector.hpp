#pragma once
// Connected-components blob detector: bright runs of each row joined by union-find with the
// overlapping runs of the row above (4- or 8-connectivity), in one pass that also sums each
// component's area, box, moments and peak. Returns every component's centroid (binary, or
// refined by intensity), area, box and peak, in raster order of the component's top run.
#include <memory>

#include "vg/detect/detector.hpp"
#include "vg/detect/run_image.hpp"

namespace vg::detect {
namespace detail {
class Components;
class WeightedCentroids;
}  // namespace detail

class BlobDetector final : public Detector {
 public:
  explicit BlobDetector(const DetectParams& params = {});
  ~BlobDetector() override;  // out of line: Components, WeightedCentroids are defined in the source
  [[nodiscard]] std::string_view name() const override { return "blob"; }

 private:
  void find(const cv::Mat& image, const cv::Rect& area) override;

  std::unique_ptr<detail::Components> components_;
  std::unique_ptr<detail::WeightedCentroids> refine_;
  RunImage runs_;
};

}  // namespace vg::detect
