#include "vg/pose4/pose4_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace vg::pose4 {
namespace {

double ratio(double x, double y) {
  const double lo = std::min(x, y), hi = std::max(x, y);
  if (hi <= 0) return 1.0;
  if (lo <= 0) return std::numeric_limits<double>::infinity();
  return hi / lo;
}

double cue_of(const detect::Target& s, MarkCue cue) {
  return cue == MarkCue::Peak ? static_cast<double>(s.peak) : static_cast<double>(s.area);
}

}  // namespace

std::string_view to_string(LostReason reason) {
  switch (reason) {
    case LostReason::None:
      return "none";
    case LostReason::TooFewLeds:
      return "fewer than two plausible LEDs";
    case LostReason::TooManyLeds:
      return "more than two plausible LEDs";
    case LostReason::MarkAmbiguous:
      return "marked LED not distinguishable";
    case LostReason::Degenerate:
      return "degenerate LED pair";
  }
  return "unknown";
}

Pose4Estimator::Pose4Estimator(std::shared_ptr<const Pose4Model> model, Device4 device,
                               PlausibilityRules rules)
    : model_(std::move(model)), device_(device), rules_(rules) {
  if (!model_) throw std::invalid_argument("Pose4Estimator: no model");
  if (!(device_.baseline_m > 0)) throw std::invalid_argument("Pose4Estimator: baseline <= 0");
  if (!(rules_.min_depth_m > 0 && rules_.max_depth_m > rules_.min_depth_m))
    throw std::invalid_argument("Pose4Estimator: depth range must satisfy 0 < min < max");
  if (!(rules_.max_area_ratio >= 1 && rules_.max_peak_ratio >= 1))
    throw std::invalid_argument("Pose4Estimator: similarity ratios must be >= 1");
  if (rules_.max_spots < 2) throw std::invalid_argument("Pose4Estimator: max_spots < 2");
}

bool Pose4Estimator::plausible_spot(const detect::Target& s) const {
  return std::isfinite(s.centre.x) && std::isfinite(s.centre.y) && s.area >= rules_.min_area_px &&
         s.area <= rules_.max_area_px && s.peak >= rules_.min_peak;
}

std::optional<Pose4> Pose4Estimator::plausible_pair(const detect::Target& a,
                                                    const detect::Target& b) const {
  if (ratio(a.area, b.area) > rules_.max_area_ratio) return std::nullopt;
  if (ratio(a.peak, b.peak) > rules_.max_peak_ratio) return std::nullopt;
  auto pose = model_->solve(a.centre, b.centre);
  if (!pose) return std::nullopt;
  const double z = pose->position_m[2];
  if (!(z >= rules_.min_depth_m && z <= rules_.max_depth_m)) return std::nullopt;
  if (device_.led_diameter_m > 0) {
    const double limit = rules_.max_size_ratio * model_->focal_px() * device_.led_diameter_m / z +
                         rules_.size_allowance_px;
    for (const detect::Target* s : {&a, &b})
      if (2 * std::sqrt(s->area / std::numbers::pi) > limit) return std::nullopt;
  }
  return pose;
}

Result Pose4Estimator::estimate(std::span<const detect::Target> spots) const {
  Result r;
  r.quality.spots_in = static_cast<int>(spots.size());
  std::vector<int> cand;
  for (int i = 0; i < static_cast<int>(spots.size()); ++i)
    if (plausible_spot(spots[i])) cand.push_back(i);
  if (cand.size() < 2) {
    r.quality.plausible_leds = static_cast<int>(cand.size());
    r.reason = LostReason::TooFewLeds;
    return r;
  }
  if (static_cast<int>(cand.size()) > rules_.max_spots) {
    r.quality.plausible_leds = static_cast<int>(cand.size());
    r.reason = LostReason::TooManyLeds;
    return r;
  }
  // A plausible LED is a spot that forms a plausible pair with another one.
  std::vector<bool> in_pair(cand.size(), false);
  int pairs = 0, first = -1, second = -1;
  std::optional<Pose4> pose;  // solved for (first, second)
  for (std::size_t i = 0; i < cand.size(); ++i)
    for (std::size_t j = i + 1; j < cand.size(); ++j)
      if (auto p = plausible_pair(spots[cand[i]], spots[cand[j]])) {
        in_pair[i] = in_pair[j] = true;
        if (pairs++ == 0) first = cand[i], second = cand[j], pose = p;
      }
  r.quality.plausible_leds = static_cast<int>(std::count(in_pair.begin(), in_pair.end(), true));
  if (r.quality.plausible_leds < 2) {
    r.reason = LostReason::TooFewLeds;
    return r;
  }
  if (r.quality.plausible_leds > 2) {
    r.reason = LostReason::TooManyLeds;
    return r;
  }

  const detect::Target& s0 = spots[first];
  const detect::Target& s1 = spots[second];
  r.quality.baseline_px = cv::norm(s1.centre - s0.centre);
  r.quality.area_ratio = ratio(s0.area, s1.area);
  r.quality.peak_ratio = ratio(s0.peak, s1.peak);

  int a = first, b = second;
  if (device_.marked != MarkedLed::None) {
    const double c0 = cue_of(s0, device_.cue), c1 = cue_of(s1, device_.cue);
    if (ratio(c0, c1) < device_.min_mark_ratio) {
      r.reason = LostReason::MarkAmbiguous;
      return r;
    }
    const int marked = c0 > c1 ? first : second;
    const int other = marked == first ? second : first;
    a = device_.marked == MarkedLed::A ? marked : other;
    b = device_.marked == MarkedLed::A ? other : marked;
  }
  if (a != first) {  // B -> A: the same midpoint, the roll turned by 180 degrees
    pose->roll_rad += pose->roll_rad > 0 ? -std::numbers::pi : std::numbers::pi;
  }
  if (device_.marked == MarkedLed::None) {
    // Identical LEDs: A and B are interchangeable, so roll is only known modulo 180 degrees.
    constexpr double half = std::numbers::pi / 2;
    if (pose->roll_rad > half || pose->roll_rad <= -half) {
      pose->roll_rad += pose->roll_rad > 0 ? -std::numbers::pi : std::numbers::pi;
      std::swap(a, b);
    }
  } else {
    r.quality.full_roll_range = true;
  }

  if (device_.led_diameter_m > 0) {
    const double mean_area = (static_cast<double>(s0.area) + s1.area) / 2;
    const double diameter_px = 2 * std::sqrt(mean_area / std::numbers::pi);
    if (diameter_px > 0) {
      const double z_size = model_->focal_px() * device_.led_diameter_m / diameter_px;
      r.quality.size_depth_m = z_size;
      // A tilted baseline is foreshortened by cos(tilt), so the baseline depth grows by 1/cos.
      r.quality.tilt_from_size_rad = std::acos(std::min(1.0, z_size / pose->position_m[2]));
    }
  }
  r.spot_index = {a, b};
  r.pose = pose;
  return r;
}

}  // namespace vg::pose4
