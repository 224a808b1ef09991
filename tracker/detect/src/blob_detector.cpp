#include "vg/detect/blob_detector.hpp"

#include "components.hpp"
#include "refine.hpp"

namespace vg::detect {

BlobDetector::BlobDetector(const DetectParams& params)
    : Detector(params),
      components_(std::make_unique<detail::Components>()),
      refine_(std::make_unique<detail::WeightedCentroids>()) {}
BlobDetector::~BlobDetector() = default;

void BlobDetector::find(const cv::Mat& image, const cv::Rect& area) {
  const DetectParams& p = params();
  runs_.encode(image, area, p.threshold);
  const detail::RefineIsa isa = detail::resolve_refine_isa();
  detail::Components& parts = *components_;
  parts.label(image, runs_, p.connectivity == Connectivity::eight ? 1 : 0);
  for (std::size_t c = 0; c < parts.size(); ++c) {
    if (!parts.is_root(c)) continue;
    const detail::Component& part = parts[c];
    const cv::Rect box = part.box();
    if (!admit(part.area, box, area)) continue;
    targets_.push_back(detail::target_of(part));
  }
  if (p.refinement == Refinement::weighted) refine_->refine(image, targets_, area, p, isa);
}

}  // namespace vg::detect
