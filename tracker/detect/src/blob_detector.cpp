#include "vg/detect/blob_detector.hpp"

#include "components.hpp"
#include "refine.hpp"

namespace vg::detect {

BlobDetector::BlobDetector(const DetectParams& params)
    : Detector(params), components_(std::make_unique<detail::Components>()) {}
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
    Target t = detail::target_of(part);
    if (p.refinement == Refinement::weighted) {
      if (const auto centre = detail::weighted_centroid(image, box, area, p, isa))
        t.centre = *centre;
    }
    targets_.push_back(t);
  }
}

}  // namespace vg::detect
