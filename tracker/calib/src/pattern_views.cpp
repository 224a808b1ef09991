#include "vg/calib/pattern_views.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <utility>

#include "vg/device/mouse6d_processor.hpp"
#include "vg/identify/identifier.hpp"

namespace vg::calib {
namespace {

// The lens is what is being estimated: on raw pixels a k1 = -0.2 lens bends a pattern near the
// image corner as much as a wrong labelling would (docs/identify.md, rigidity), so the
// rigidity test is relaxed as that page says.
device::Mouse6dProcessing processing_for(const identify::Pattern& pattern) {
  device::Mouse6dProcessing p = device::default_mouse6d_processing();
  p.pattern = pattern;
  p.identify.max_rigidity = 3.0;
  p.identify.rigidity_tolerance = 1.0;
  return p;
}

// The corner LEDs' indices in convex order (by angle about their centroid, pattern plane).
std::array<int, 4> corners_in_order(const identify::Pattern& pattern) {
  std::vector<int> corners;
  cv::Point2d centre{0, 0};
  for (int i = 0; i < static_cast<int>(pattern.leds().size()); ++i) {
    if (pattern.leds()[i].role != identify::LedRole::Corner) continue;
    corners.push_back(i);
    centre += cv::Point2d(pattern.leds()[i].position_m.x, pattern.leds()[i].position_m.y);
  }
  centre *= 0.25;
  const auto angle = [&](int i) {
    const auto& p = pattern.leds()[i].position_m;
    return std::atan2(p.y - centre.y, p.x - centre.x);
  };
  std::sort(corners.begin(), corners.end(), [&](int a, int b) { return angle(a) < angle(b); });
  return {corners[0], corners[1], corners[2], corners[3]};
}

// How the pattern is turned, coarsely: for the two pairs of opposite edges, whether one looks
// longer than the other relative to its length on the pattern (-1, 0, 1 each): 9 classes.
int tilt_class(const PatternView& v, const std::vector<int>& corner_slot) {
  double ratio[4];
  for (int k = 0; k < 4; ++k) {
    const int a = corner_slot[k], b = corner_slot[(k + 1) % 4];
    const double image = cv::norm(v.image_px[a] - v.image_px[b]);
    const double model = cv::norm(v.object_m[a] - v.object_m[b]);
    ratio[k] = image / model;
  }
  const auto bin = [](double x, double y) {
    const double d = (x - y) / (x + y);
    return d < -0.03 ? 0 : (d > 0.03 ? 2 : 1);
  };
  return 3 * bin(ratio[0], ratio[2]) + bin(ratio[1], ratio[3]);
}

int cell_of(cv::Point2f p, cv::Size size) {
  const int c =
      std::clamp(static_cast<int>(p.x * kCoverageCols / size.width), 0, kCoverageCols - 1);
  const int r =
      std::clamp(static_cast<int>(p.y * kCoverageRows / size.height), 0, kCoverageRows - 1);
  return r * kCoverageCols + c;
}

CalibrationResult fit(const std::vector<PatternView>& views, cv::Size size,
                      const CalibrationOptions& options) {
  std::vector<std::vector<cv::Point3f>> object;
  std::vector<std::vector<cv::Point2f>> image;
  for (const auto& v : views) {
    object.push_back(v.object_m);
    image.push_back(v.image_px);
  }
  CalibrationResult r = calibrate_from_points(object, image, size, options);
  r.view_names.clear();
  for (const auto& v : views) r.view_names.push_back("frame " + std::to_string(v.frame));
  return r;
}

}  // namespace

PatternCalibration calibrate_from_views(std::vector<PatternView> views, cv::Size image_size,
                                        const CalibrationOptions& options, std::size_t min_views) {
  if (views.size() < std::max<std::size_t>(min_views, 3)) {
    throw CalibrationError("self-calibration needs at least " +
                           std::to_string(std::max<std::size_t>(min_views, 3)) +
                           " views of the pattern, got " + std::to_string(views.size()));
  }
  PatternCalibration out{fit(views, image_size, options), views.size(), 0};
  for (int round = 0; round < 2; ++round) {
    std::vector<double> sorted = out.result.per_view_rms_px;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    const double limit = std::max(3.0 * sorted[sorted.size() / 2], 0.05);
    std::vector<PatternView> kept;
    for (std::size_t i = 0; i < views.size(); ++i)
      if (out.result.per_view_rms_px[i] <= limit) kept.push_back(views[i]);
    if (kept.size() == views.size() || kept.size() < min_views) break;
    out.views_dropped += views.size() - kept.size();
    views = std::move(kept);
    out.result = fit(views, image_size, options);
  }
  out.views_used = views.size();
  return out;
}

int Coverage::cells_covered() const {
  return static_cast<int>(
      std::count_if(leds_in_cell.begin(), leds_in_cell.end(), [](int n) { return n > 0; }));
}

std::string Coverage::picture() const {
  std::string out;
  for (int r = 0; r < kCoverageRows; ++r) {
    out += '|';
    for (int c = 0; c < kCoverageCols; ++c) {
      const int n = leds_in_cell[r * kCoverageCols + c];
      out += n >= 20 ? '#' : n >= 5 ? '+' : n > 0 ? '.' : ' ';
    }
    out += "|\n";
  }
  return out;
}

PatternViewCollector::PatternViewCollector(identify::Pattern pattern, double fov_deg)
    : pattern_(std::move(pattern)), fov_deg_(fov_deg) {
  if (!(std::isfinite(fov_deg) && fov_deg >= 1 && fov_deg <= 170))
    throw std::invalid_argument("field of view must be 1 to 170 degrees");
  processor_ = std::make_unique<device::Mouse6dProcessor>(device::CameraSource::from_fov(fov_deg_),
                                                          processing_for(pattern_));
}

PatternViewCollector::~PatternViewCollector() = default;

bool PatternViewCollector::add(const Frame& frame) {
  const cv::Size size = frame.image.size();
  if (frames_ == 0) size_ = size;
  if (size != size_) {
    throw std::invalid_argument("frame " + std::to_string(frame.index) + " is " +
                                std::to_string(size.width) + "x" + std::to_string(size.height) +
                                ", the first was " + std::to_string(size_.width) + "x" +
                                std::to_string(size_.height));
  }
  ++frames_;
  const device::Mouse6dResult r = processor_->process(frame);
  if (!r.identification.identified()) return false;
  PatternView view;
  view.frame = frame.index;
  for (const auto& p : identify::labelled_points(pattern_, r.identification, r.blobs)) {
    view.led.push_back(p.led);
    view.object_m.emplace_back(static_cast<float>(p.pattern_m.x), static_cast<float>(p.pattern_m.y),
                               0.0f);
    view.image_px.emplace_back(static_cast<float>(p.image_px.x), static_cast<float>(p.image_px.y));
  }
  // Every corner and identification LED: a view missing one is a weaker homography.
  int needed = 0;
  for (const auto& led : pattern_.leds()) needed += led.role != identify::LedRole::Trigger;
  if (static_cast<int>(view.image_px.size()) < needed) return false;
  for (const auto& p : view.image_px) ++coverage_.leds_in_cell[cell_of(p, size_)];
  views_.push_back(std::move(view));
  return true;
}

std::vector<PatternView> PatternViewCollector::select(std::size_t max_views) const {
  if (views_.size() <= max_views) return views_;
  // Per view, where the corner LEDs are in its point list (labelled_points keeps LED order).
  const std::array<int, 4> corners = corners_in_order(pattern_);
  std::map<int, std::vector<const PatternView*>> classes;  // (cell, tilt) -> views, in time
  for (const auto& v : views_) {
    std::vector<int> corner_slot;
    for (int c : corners)
      corner_slot.push_back(
          static_cast<int>(std::find(v.led.begin(), v.led.end(), c) - v.led.begin()));
    cv::Point2f centre{0, 0};
    for (const auto& p : v.image_px) centre += p;
    centre *= 1.0f / static_cast<float>(v.image_px.size());
    classes[cell_of(centre, size_) * 9 + tilt_class(v, corner_slot)].push_back(&v);
  }
  // Round robin over the classes; within a class the views at the van der Corput points of
  // its time span (the middle, then the quarters, ...), so each class's picks spread in time.
  std::vector<PatternView> out;
  std::map<int, std::vector<bool>> used;
  for (auto& [key, list] : classes) used[key].assign(list.size(), false);
  for (std::uint32_t round = 0; out.size() < max_views; ++round) {
    bool any = false;
    for (auto& [key, list] : classes) {
      if (out.size() >= max_views) break;
      std::vector<bool>& taken = used[key];
      double x = 0, scale = 0.5;  // van der Corput, base 2
      for (std::uint32_t k = round; k; k >>= 1, scale *= 0.5) x += (k & 1) * scale;
      std::size_t i = std::min(list.size() - 1, static_cast<std::size_t>(x * list.size()));
      for (std::size_t tries = 0; tries < list.size() && taken[i]; ++tries)
        i = (i + 1) % list.size();
      if (taken[i]) continue;
      taken[i] = true;
      out.push_back(*list[i]);
      any = true;
    }
    if (!any) break;
  }
  std::sort(out.begin(), out.end(),
            [](const PatternView& a, const PatternView& b) { return a.frame < b.frame; });
  return out;
}

}  // namespace vg::calib
