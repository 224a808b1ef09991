#include "vg/detect/red_blue_detector.hpp"

#include <algorithm>
#include <cstdlib>

#include "bit_plane.hpp"
#include "components.hpp"
#include "refine.hpp"

namespace vg::detect {

RedBlueDetector::RedBlueDetector(const DetectParams& params)
    : Detector(params),
      plane_(std::make_unique<detail::BitPlane>()),
      components_(std::make_unique<detail::Components>()),
      refine_(std::make_unique<detail::WeightedCentroids>()) {}
RedBlueDetector::~RedBlueDetector() = default;

namespace {

constexpr std::uint64_t row_bit(int y) { return std::uint64_t{1} << (y & 63); }

// Calls f(x0, x1, run) for every maximal column interval covered by a run of [a, a_end) of
// one row and by none of the runs [b, b_end) of another (both sorted, disjoint).
template <class F>
void for_each_uncovered(const Run* a, const Run* a_end, const Run* b, const Run* b_end, F&& f) {
  for (; a != a_end; ++a) {
    while (b != b_end && b->x1 < a->x0) ++b;
    int x = a->x0;
    for (const Run* k = b; x <= a->x1; ++k) {
      if (k == b_end || k->x0 > a->x1) {
        f(x, a->x1, a);
        break;
      }
      if (k->x0 > x) f(x, k->x0 - 1, a);
      x = k->x1 + 1;
    }
  }
}

}  // namespace

inline void RedBlueDetector::mark_red(const Run& run) {
  const int red2 = run.x0 + run.x1;
  const std::uint64_t bit = row_bit(run.y);
  if (red2 % 2 == 0) {
    columns_[static_cast<std::size_t>(red2 / 2 - x0_)].exact |= bit;
  } else {
    columns_[static_cast<std::size_t>((red2 - 1) / 2 - x0_)].left |= bit;
    columns_[static_cast<std::size_t>((red2 + 1) / 2 - x0_)].right |= bit;
  }
}

inline void RedBlueDetector::open_columns(int x0, int x1, int y) {
  for (int x = x0; x <= x1; ++x) columns_[static_cast<std::size_t>(x - x0_)] = Column{y, 0, 0, 0};
}

// Column x was bright from its start row to `bottom`: its blue mark is at row
// (start + bottom) / 2, on a half pixel when the sum is odd. A red mark on the row(s) it
// touches is a junction of the component of `run` (the run of row `bottom` holding x).
void RedBlueDetector::close_column(int x, int bottom, std::size_t run) {
  const Column& c = columns_[static_cast<std::size_t>(x - x0_)];
  const int blue2 = c.start + bottom;
  for (const int row : {blue2 / 2, (blue2 + 1) / 2}) {
    int red2 = 0;
    if (bottom - c.start < 64) {  // at most 64 rows: no two rows share a bit
      const std::uint64_t bit = row_bit(row);
      if ((c.exact & bit) != 0) {
        red2 = 2 * x;
      } else if ((c.left & bit) != 0) {
        red2 = 2 * x + 1;
      } else if ((c.right & bit) != 0) {
        red2 = 2 * x - 1;
      } else {
        continue;
      }
    } else {  // a longer vertical run: look the run up
      const int k = runs_.find(row, x);
      if (k < 0) continue;
      const Run& r = runs_[static_cast<std::size_t>(k)];
      red2 = r.x0 + r.x1;
      if (std::abs(red2 - 2 * x) > 1) continue;
    }
    Junction& j = junctions_[static_cast<std::size_t>(components_->of_run(run))];
    if (j.x2 < 0) j = Junction{red2, blue2};
    return;
  }
}

RedBlueDetector::Junction RedBlueDetector::middle_junction(const cv::Mat& image, int c,
                                                           const cv::Rect& box) {
  const int t = params().threshold;
  const int top = box.y;
  const int bottom = box.y + box.height - 1;
  const std::size_t step = image.step[0];
  // The bright vertical run of column x through row y: a column's bright pixels next to the
  // component are the component's, so the run stays inside its box.
  const auto blue2_of = [&](int x, int y) {
    const std::uint8_t* col = image.ptr<std::uint8_t>(0) + x;
    int s = y;
    while (s > top && col[static_cast<std::size_t>(s - 1) * step] > t) --s;
    int e = y;
    while (e < bottom && col[static_cast<std::size_t>(e + 1) * step] > t) ++e;
    return s + e;
  };
  const int mid2 = top + bottom;  // twice the middle row: one row, or two when odd
  for (int y = mid2 / 2; y <= (mid2 + 1) / 2; ++y) {
    const int first = runs_.find_overlap(y, box.x, box.x + box.width - 1);
    if (first < 0) continue;
    const int end = runs_.row_begin(y + 1);
    for (int k = first; k < end; ++k) {
      const Run& r = runs_[static_cast<std::size_t>(k)];
      if (r.x0 >= box.x + box.width) break;
      if (components_->of_run(static_cast<std::size_t>(k)) != c) continue;
      // The red mark's column(s): the centre column, or the two beside a half-pixel centre.
      const int red2 = r.x0 + r.x1;
      for (int x = red2 / 2; x <= (red2 + 1) / 2; ++x) {
        const int blue2 = blue2_of(x, y);
        if (y == blue2 / 2 || y == (blue2 + 1) / 2) return Junction{red2, blue2};
      }
    }
  }
  return Junction{};
}

void RedBlueDetector::sweep_junctions() {
  // Vertical scan lines, followed row by row from the horizontal runs: a column's vertical
  // run opens on the row where the column turns bright (the parts of this row's runs not
  // covered by the previous row's) and closes on the first row where it is dark again (the
  // parts of the previous row's runs not covered by this row's). Rows without runs are
  // skipped: a row after a gap closes every column of the last row with runs.
  const Run* all = runs_.row_data(runs_.first_row());
  const std::size_t n = runs_.size();
  const Run* prev = all;
  const Run* prev_end = all;
  int prev_y = runs_.first_row() - 2;
  const auto close = [&](const Run* from, const Run* to, int bottom) {
    for (const Run* r = from; r != to; ++r) {
      for (int x = r->x0; x <= r->x1; ++x) {
        if (has_red(x)) close_column(x, bottom, static_cast<std::size_t>(r - all));
      }
    }
  };
  for (std::size_t j = 0; j < n;) {
    const int y = all[j].y;
    const Run* cur = all + j;
    while (j < n && all[j].y == y) ++j;
    const Run* cur_end = all + j;
    if (prev_y != y - 1) {
      close(prev, prev_end, prev_y);
      prev = prev_end = cur;
    }
    for_each_uncovered(cur, cur_end, prev, prev_end,
                       [&](int x0, int x1, const Run*) { open_columns(x0, x1, y); });
    for (const Run* r = cur; r != cur_end; ++r) mark_red(*r);
    for_each_uncovered(prev, prev_end, cur, cur_end, [&](int x0, int x1, const Run* r) {
      for (int x = x0; x <= x1; ++x) {
        if (has_red(x)) close_column(x, y - 1, static_cast<std::size_t>(r - all));
      }
    });
    prev = cur;
    prev_end = cur_end;
    prev_y = y;
  }
  close(prev, prev_end, prev_y);
}

bool RedBlueDetector::find_on_plane(const cv::Mat& image, const cv::Rect& area) {
  const DetectParams& p = params();
  if (!plane_->label(image, area, p.threshold, 1, true, runs_.isa())) return false;
  const auto parts = plane_->components();
  const std::size_t start = targets_.size();
  const std::size_t found = found_;
  std::size_t kept = start;  // written in place, as in BlobDetector::find
  targets_.resize(kept + parts.size());
  for (const detail::PlaneComponent& part : parts) {
    if (part.junction_x2 < 0) {
      if (!passes(part.area, detail::box_of(part), area)) continue;
      // A target without a junction on its middle row: the run labelling's sweep decides.
      targets_.resize(start);
      found_ = found;
      return false;
    }
    if (!admit(part.area, detail::box_of(part), area, kept)) continue;
    Target& t = targets_[kept++];
    t.area = part.area;
    t.bbox = detail::box_of(part);
    t.peak = part.peak;
    t.centre = p.refinement == Refinement::binary
                   ? detail::centroid_of(part)
                   : cv::Point2d(part.junction_x2 / 2.0, part.junction_y2 / 2.0);
  }
  targets_.resize(kept);
  keep_best();
  return true;
}

void RedBlueDetector::find(const cv::Mat& image, const cv::Rect& area) {
  const DetectParams& p = params();
  const detail::RefineIsa isa = detail::resolve_refine_isa();
  if (find_on_plane(image, area)) {
    if (p.refinement == Refinement::weighted) refine_->refine(image, targets_, area, p, isa);
    return;
  }
  runs_.encode(image, area, p.threshold);
  detail::Components& parts = *components_;
  parts.label(image, runs_, 1);
  x0_ = area.x;
  bool swept = false;
  for (std::size_t c = 0; c < parts.size(); ++c) {
    if (!parts.is_root(c)) continue;
    const detail::Component& part = parts[c];
    const cv::Rect box = part.box();
    if (!passes(part.area, box, area)) continue;
    Junction j = middle_junction(image, static_cast<int>(c), box);
    if (j.x2 < 0) {  // not on the middle row: the first junction of the sweep, if any
      if (!swept) {
        junctions_.assign(parts.size(), Junction{});
        if (columns_.size() < static_cast<std::size_t>(area.width)) {
          columns_.resize(static_cast<std::size_t>(area.width));
        }
        sweep_junctions();
        swept = true;
      }
      j = junctions_[c];
      if (j.x2 < 0) continue;
    }
    if (!admit(part.area, box, area)) continue;
    Target t = detail::target_of(part);
    t.centre = cv::Point2d(j.x2 / 2.0, j.y2 / 2.0);  // the junction (half pixels)
    if (p.refinement == Refinement::binary) {
      t.centre = part.centroid();
    }
    targets_.push_back(t);
  }
  keep_best();
  if (p.refinement == Refinement::weighted) refine_->refine(image, targets_, area, p, isa);
}

}  // namespace vg::detect
