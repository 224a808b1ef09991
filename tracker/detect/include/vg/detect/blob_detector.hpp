#pragma once
// Connected-components blob detector: bright runs of each row joined by union-find with the
// overlapping runs of the row above (4- or 8-connectivity), in one pass that also sums each
// component's area, box, moments and peak. Returns every component's centroid (binary, or
// refined by intensity), area, box and peak, in raster order of the component's top run.
#include <vector>

#include "vg/detect/detector.hpp"
#include "vg/detect/run_image.hpp"

namespace vg::detect {

class BlobDetector final : public Detector {
 public:
  explicit BlobDetector(const DetectParams& params = {});
  ~BlobDetector() override;  // out of line: Blob is defined in the source
  [[nodiscard]] std::string_view name() const override { return "blob"; }

 private:
  void find(const cv::Mat& image, const cv::Rect& area) override;

  struct Blob;
  int root(int b);
  int merge(int a, int b);

  std::vector<Blob> blobs_;  // one per run that starts a component; merged ones point to a root
  std::vector<int> label_;   // per run: its blob (resolve with root())
  RunImage runs_;
};

}  // namespace vg::detect
