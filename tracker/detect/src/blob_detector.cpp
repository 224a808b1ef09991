#include "vg/detect/blob_detector.hpp"

#include <algorithm>
#include <numeric>

#include "refine.hpp"

namespace vg::detect {

BlobDetector::BlobDetector(const DetectParams& params) : Detector(params) {}

namespace {

int find_root(std::vector<int>& parent, int i) {
  while (parent[static_cast<std::size_t>(i)] != i) {
    auto& p = parent[static_cast<std::size_t>(i)];
    p = parent[static_cast<std::size_t>(p)];  // path halving
    i = p;
  }
  return i;
}

// The smaller index becomes the root, so every root is the first run (raster order) of its
// component and labels can be given in one forward pass.
void unite(std::vector<int>& parent, int a, int b) {
  const int ra = find_root(parent, a);
  const int rb = find_root(parent, b);
  if (ra < rb) {
    parent[static_cast<std::size_t>(rb)] = ra;
  } else if (rb < ra) {
    parent[static_cast<std::size_t>(ra)] = rb;
  }
}

}  // namespace

void BlobDetector::find(const cv::Mat& image, const cv::Rect& area) {
  const DetectParams& p = params();
  runs_.encode(image, area, p.threshold);
  const auto n = runs_.size();
  parent_.resize(n);
  std::iota(parent_.begin(), parent_.end(), 0);

  // Runs of adjacent rows touch when their column ranges overlap (4-connectivity) or overlap
  // after growing by one pixel (8-connectivity: diagonal neighbours).
  const int grow = p.connectivity == Connectivity::eight ? 1 : 0;
  for (int y = runs_.first_row() + 1; y < runs_.end_row(); ++y) {
    int i = runs_.row_begin(y - 1);
    const int i_end = runs_.row_begin(y);
    int j = i_end;
    const int j_end = runs_.row_begin(y + 1);
    while (i < i_end && j < j_end) {
      const Run& a = runs_[static_cast<std::size_t>(i)];
      const Run& b = runs_[static_cast<std::size_t>(j)];
      if (a.x0 <= b.x1 + grow && b.x0 <= a.x1 + grow) unite(parent_, i, j);
      if (a.x1 < b.x1) {
        ++i;
      } else {
        ++j;
      }
    }
  }

  label_.resize(n);
  blobs_.clear();
  peaks_.clear();
  // Every parent has a smaller index than its child (roots are minima, path halving only
  // moves links downwards), so the parent's label is known when the child is reached: the
  // label of a run is its parent's, no root search needed.
  for (std::size_t r = 0; r < n; ++r) {
    const int up = parent_[r];
    const Run& run = runs_[r];
    if (up == static_cast<int>(r)) {
      label_[r] = static_cast<int>(blobs_.size());
      blobs_.push_back(Blob{0, 0, 0, run.x0, run.y, run.x1, run.y});
      peaks_.push_back(0);
    } else {
      label_[r] = label_[static_cast<std::size_t>(up)];
    }
    const auto l = static_cast<std::size_t>(label_[r]);
    Blob& b = blobs_[l];
    const int len = run.x1 - run.x0 + 1;
    b.area += len;
    b.sum_x2 += static_cast<std::int64_t>(len) * (run.x0 + run.x1);
    b.sum_y += static_cast<std::int64_t>(len) * run.y;
    b.x0 = std::min(b.x0, run.x0);
    b.x1 = std::max(b.x1, run.x1);
    b.y1 = run.y;
    peaks_[l] = std::max(peaks_[l], detail::run_peak(image, run));
  }

  for (std::size_t l = 0; l < blobs_.size(); ++l) {
    const Blob& b = blobs_[l];
    const cv::Rect box(b.x0, b.y0, b.x1 - b.x0 + 1, b.y1 - b.y0 + 1);
    if (!admit(b.area, box, area)) continue;
    Target t;
    t.area = b.area;
    t.bbox = box;
    t.peak = peaks_[l];
    t.centre = cv::Point2d(static_cast<double>(b.sum_x2) / (2.0 * b.area),
                           static_cast<double>(b.sum_y) / b.area);
    if (p.refinement == Refinement::weighted) {
      if (const auto c = detail::weighted_centroid(image, box, area, p)) t.centre = *c;
    }
    targets_.push_back(t);
  }
}

}  // namespace vg::detect
