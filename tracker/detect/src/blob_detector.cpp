#include "vg/detect/blob_detector.hpp"

#include <algorithm>
#include <cstdint>

#include "refine.hpp"
#include "run_peak.hpp"

namespace vg::detect {

// Sums of one component (or of a part that was merged into another: parent != itself).
struct BlobDetector::Blob {
  std::int64_t sum_x2;  // sum over pixels of 2x (integer run centres)
  std::int64_t sum_y;
  int area;
  int x0, y0, x1, y1;
  int parent;
  detail::PeakAcc peak;
};

BlobDetector::BlobDetector(const DetectParams& params) : Detector(params) {}
BlobDetector::~BlobDetector() = default;

int BlobDetector::root(int b) {
  while (blobs_[static_cast<std::size_t>(b)].parent != b) {
    int& p = blobs_[static_cast<std::size_t>(b)].parent;
    p = blobs_[static_cast<std::size_t>(p)].parent;  // path halving
    b = p;
  }
  return b;
}

// Joins two roots; the smaller index (the component that started first in raster order)
// stays the root and takes the other's sums.
int BlobDetector::merge(int a, int b) {
  if (a == b) return a;
  if (b < a) std::swap(a, b);
  Blob& to = blobs_[static_cast<std::size_t>(a)];
  Blob& from = blobs_[static_cast<std::size_t>(b)];
  from.parent = a;
  to.sum_x2 += from.sum_x2;
  to.sum_y += from.sum_y;
  to.area += from.area;
  to.x0 = std::min(to.x0, from.x0);
  to.y0 = std::min(to.y0, from.y0);
  to.x1 = std::max(to.x1, from.x1);
  to.y1 = std::max(to.y1, from.y1);
  to.peak.merge(from.peak);
  return a;
}

void BlobDetector::find(const cv::Mat& image, const cv::Rect& area) {
  const DetectParams& p = params();
  runs_.encode(image, area, p.threshold);
  const std::size_t n = runs_.size();
  if (label_.size() < n) label_.resize(n);
  blobs_.clear();

  // Runs of adjacent rows touch when their column ranges overlap (4-connectivity) or overlap
  // after growing by one pixel (8-connectivity: diagonal neighbours). Each run joins the
  // component of the runs above it that it touches (merging them when there are several) or
  // starts a new one; its pixels are added to the component's sums at once.
  const int grow = p.connectivity == Connectivity::eight ? 1 : 0;
  // The runs are visited in raster order; rows without runs cost nothing.
  int y = runs_.first_row() - 2;  // row of the current run
  int row_start = 0;              // its first run
  int i = 0;                      // first run of the row above that may touch it
  int prev_end = 0;               // end of the runs of the row above (i == prev_end: none)
  const std::uint8_t* row = nullptr;
  for (int j = 0; j < static_cast<int>(n); ++j) {
    const Run& run = runs_[static_cast<std::size_t>(j)];
    if (run.y != y) {
      i = run.y == y + 1 ? row_start : j;
      prev_end = j;
      row_start = j;
      y = run.y;
      row = image.ptr<std::uint8_t>(y);
    }
    while (i < prev_end && runs_[static_cast<std::size_t>(i)].x1 + grow < run.x0) ++i;
    int label = -1;
    for (int k = i; k < prev_end && runs_[static_cast<std::size_t>(k)].x0 <= run.x1 + grow; ++k) {
      const int r = root(label_[static_cast<std::size_t>(k)]);
      label = label < 0 ? r : merge(label, r);
    }
    const int len = run.x1 - run.x0 + 1;
    if (label < 0) {
      label = static_cast<int>(blobs_.size());
      blobs_.push_back(Blob{0, 0, 0, run.x0, run.y, run.x1, run.y, label, {}});
    }
    label_[static_cast<std::size_t>(j)] = label;
    Blob& b = blobs_[static_cast<std::size_t>(label)];
    b.area += len;
    b.sum_x2 += static_cast<std::int64_t>(len) * (run.x0 + run.x1);
    b.sum_y += static_cast<std::int64_t>(len) * run.y;
    b.x0 = std::min(b.x0, run.x0);
    b.x1 = std::max(b.x1, run.x1);
    b.y1 = run.y;
    b.peak.add(row, run.x0, run.x1, image.cols);
  }

  for (std::size_t l = 0; l < blobs_.size(); ++l) {
    const Blob& b = blobs_[l];
    if (b.parent != static_cast<int>(l)) continue;
    const cv::Rect box(b.x0, b.y0, b.x1 - b.x0 + 1, b.y1 - b.y0 + 1);
    if (!admit(b.area, box, area)) continue;
    Target t;
    t.area = b.area;
    t.bbox = box;
    t.peak = b.peak.value();
    t.centre = cv::Point2d(static_cast<double>(b.sum_x2) / (2.0 * b.area),
                           static_cast<double>(b.sum_y) / b.area);
    if (p.refinement == Refinement::weighted) {
      if (const auto c = detail::weighted_centroid(image, box, area, p)) t.centre = *c;
    }
    targets_.push_back(t);
  }
}

}  // namespace vg::detect
