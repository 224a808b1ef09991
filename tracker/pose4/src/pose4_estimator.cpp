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

std::optional<Pose4Estimator::Pair> Pose4Estimator::choose(
    std::span<const detect::Target> spots, const std::vector<int>& cand,
    const std::vector<Pair>& pairs, const std::optional<ExpectedPair>& expected) const {
  auto unique = [&](auto&& accept) -> std::optional<Pair> {
    std::optional<Pair> found;
    for (const Pair& p : pairs) {
      if (!accept(p)) continue;
      if (found) return std::nullopt;  // two of them: no choice
      found = p;
    }
    return found;
  };
  if (expected) {
    // The pairs with a spot within reach of each expected position; of several, the nearest
    // when the next one is farther by at least half the reach (e.g. a hot pixel beside an LED).
    auto distance = [&](const Pair& q) {
      const double d01 = cv::norm(spots[q.first].centre - expected->centre[0]) +
                         cv::norm(spots[q.second].centre - expected->centre[1]);
      const double d10 = cv::norm(spots[q.first].centre - expected->centre[1]) +
                         cv::norm(spots[q.second].centre - expected->centre[0]);
      const bool near01 =
          cv::norm(spots[q.first].centre - expected->centre[0]) <= expected->reach_px &&
          cv::norm(spots[q.second].centre - expected->centre[1]) <= expected->reach_px;
      const bool near10 =
          cv::norm(spots[q.first].centre - expected->centre[1]) <= expected->reach_px &&
          cv::norm(spots[q.second].centre - expected->centre[0]) <= expected->reach_px;
      const double inf = std::numeric_limits<double>::infinity();
      return std::min(near01 ? d01 : inf, near10 ? d10 : inf);
    };
    const Pair* best = nullptr;
    double best_d = std::numeric_limits<double>::infinity(), second_d = best_d;
    for (const Pair& q : pairs) {
      const double d = distance(q);
      if (d < best_d) {
        second_d = best_d, best_d = d, best = &q;
      } else if (d < second_d) {
        second_d = d;
      }
    }
    if (best && std::isfinite(best_d) && second_d >= best_d + 0.5 * expected->reach_px)
      return *best;
  }
  if (!(rules_.dominance_ratio > 0)) return std::nullopt;
  return unique([&](const Pair& q) {
    const double smaller = std::min(spots[q.first].area, spots[q.second].area);
    for (int c : cand)
      if (c != q.first && c != q.second && smaller < rules_.dominance_ratio * spots[c].area)
        return false;
    return true;
  });
}

Result Pose4Estimator::estimate(std::span<const detect::Target> spots,
                                const std::optional<ExpectedPair>& expected) const {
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
  std::vector<Pair> pairs;
  for (std::size_t i = 0; i < cand.size(); ++i)
    for (std::size_t j = i + 1; j < cand.size(); ++j)
      if (auto p = plausible_pair(spots[cand[i]], spots[cand[j]])) {
        in_pair[i] = in_pair[j] = true;
        pairs.push_back({cand[i], cand[j], *p});
      }
  r.quality.plausible_leds = static_cast<int>(std::count(in_pair.begin(), in_pair.end(), true));
  if (r.quality.plausible_leds < 2) {
    r.reason = LostReason::TooFewLeds;
    return r;
  }
  std::optional<Pair> chosen = pairs.front();
  if (r.quality.plausible_leds > 2) chosen = choose(spots, cand, pairs, expected);
  if (!chosen) {
    r.reason = LostReason::TooManyLeds;
    return r;
  }
  const int first = chosen->first, second = chosen->second;
  std::optional<Pose4> pose = chosen->pose;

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
