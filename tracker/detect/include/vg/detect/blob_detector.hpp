#pragma once
// Connected-components blob detector (4- or 8-connectivity). With AVX-512 each component is
// flooded on a bit plane of the bright pixels (bit_plane_labels.hpp); otherwise, and for
// frames the flood cannot settle, the bright runs of each row are joined by union-find with
// the overlapping runs of the row above in one pass. Either way each component's area, box,
// moments and peak are summed as it is found, with the same results. Returns every component's
// centroid (binary, or refined by intensity), area, box and peak, in raster order of the
// component's top run.
#include <memory>
#include <vector>

#include "vg/detect/detector.hpp"
#include "vg/detect/run_image.hpp"

namespace vg::detect {
namespace detail {
class BitPlane;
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

  std::unique_ptr<detail::BitPlane> plane_;
  std::vector<std::size_t> part_of_;  // per target: its component on the plane
  std::unique_ptr<detail::Components> components_;
  std::unique_ptr<detail::WeightedCentroids> refine_;
  RunImage runs_;
};

}  // namespace vg::detect
