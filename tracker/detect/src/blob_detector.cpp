#include "vg/detect/blob_detector.hpp"

#include "bit_plane.hpp"
#include "components.hpp"
#include "refine.hpp"

namespace vg::detect {

BlobDetector::BlobDetector(const DetectParams& params)
    : Detector(params),
      plane_(std::make_unique<detail::BitPlane>()),
      components_(std::make_unique<detail::Components>()),
      refine_(std::make_unique<detail::WeightedCentroids>()) {}
BlobDetector::~BlobDetector() = default;

void BlobDetector::find(const cv::Mat& image, const cv::Rect& area) {
  const DetectParams& p = params();
  const int grow = p.connectivity == Connectivity::eight ? 1 : 0;
  const detail::RefineIsa isa = detail::resolve_refine_isa();
  const bool weighted = p.refinement == Refinement::weighted;
  if (plane_->label(image, area, p.threshold, grow, false, runs_.isa())) {
    // Written in place (a push_back per target cost ~4 ns in calls), then cut to those kept.
    // With the weighted refinement the binary centroid (two divisions) is only worked out
    // for the targets it leaves as they are.
    const auto parts = plane_->components();
    std::size_t kept = targets_.size();
    targets_.resize(kept + parts.size());
    part_of_.resize(kept + parts.size());
    for (std::size_t c = 0; c < parts.size(); ++c) {
      const detail::PlaneComponent& part = parts[c];
      if (!admit(part.area, detail::box_of(part), area, kept)) continue;
      Target& t = targets_[kept];
      t.area = part.area;
      t.bbox = detail::box_of(part);
      t.peak = part.peak;
      if (!weighted) t.centre = detail::centroid_of(part);
      part_of_[kept++] = c;
    }
    targets_.resize(kept);
    keep_best(&part_of_);
    kept = targets_.size();
    if (weighted) {
      refine_->refine(image, targets_, area, p, isa);
      for (std::size_t i = 0; i < kept; ++i) {
        if (!refine_->refined(i)) targets_[i].centre = detail::centroid_of(parts[part_of_[i]]);
      }
    }
    return;
  }
  runs_.encode(image, area, p.threshold);
  detail::Components& parts = *components_;
  parts.label(image, runs_, grow);
  for (std::size_t c = 0; c < parts.size(); ++c) {
    if (!parts.is_root(c)) continue;
    const detail::Component& part = parts[c];
    if (!admit(part.area, part.box(), area)) continue;
    targets_.push_back(detail::target_of(part));
  }
  keep_best();
  if (weighted) refine_->refine(image, targets_, area, p, isa);
}

}  // namespace vg::detect
