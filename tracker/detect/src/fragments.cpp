#include "vg/detect/fragments.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <string>

namespace vg::detect {
namespace {

// Distance from p to the nearest point of the pixel box (pixel centres x .. x + width - 1).
double distance_to_box(cv::Point2d p, const cv::Rect& box) {
  const double dx = std::max({box.x - p.x, 0.0, p.x - (box.x + box.width - 1)});
  const double dy = std::max({box.y - p.y, 0.0, p.y - (box.y + box.height - 1)});
  return std::hypot(dx, dy);
}

bool usable(const Target& t) {
  return t.area > 0 && std::isfinite(t.centre.x) && std::isfinite(t.centre.y);
}

bool is_fragment_of(const Target& f, const Target& host, const FragmentRules& rules) {
  if (!(f.area <= rules.max_area_ratio * host.area)) return false;
  if (!(f.peak <= rules.max_peak_ratio * host.peak)) return false;
  const double radius = std::sqrt(host.area / std::numbers::pi);
  return distance_to_box(host.centre, f.bbox) <= rules.reach_radii * radius + rules.reach_px;
}

void merge_into(Target& host, const Target& f) {
  const double a = host.area, b = f.area;
  host.centre = (host.centre * a + f.centre * b) * (1.0 / (a + b));
  host.area += f.area;
  host.bbox |= f.bbox;
  host.peak = std::max(host.peak, f.peak);
}

}  // namespace

const char* fragment_rules_problem(const FragmentRules& r) {
  if (!(r.max_area_ratio >= 0 && r.max_area_ratio < 1))
    return "fragment max_area_ratio must be in [0, 1)";
  if (!(r.max_peak_ratio >= 0 && r.max_peak_ratio <= 1))
    return "fragment max_peak_ratio must be in [0, 1]";
  if (!(r.reach_radii >= 0 && r.reach_radii <= 100)) return "fragment reach_radii must be 0..100";
  if (!(r.reach_px >= 0 && r.reach_px <= 1000)) return "fragment reach_px must be 0..1000 px";
  return "";
}

int remove_fragments(std::vector<Target>& targets, const FragmentRules& rules) {
  if (const std::string problem = fragment_rules_problem(rules); !problem.empty())
    throw std::invalid_argument("remove_fragments: " + problem);
  if (!rules.enabled || targets.size() < 2) return 0;
  // The usual frame (LEDs of one size, nothing much smaller beside them) costs one pass and no
  // allocation.
  int smallest = std::numeric_limits<int>::max(), largest = 0;
  for (const Target& t : targets)
    if (usable(t)) smallest = std::min(smallest, t.area), largest = std::max(largest, t.area);
  if (!(smallest <= rules.max_area_ratio * largest)) return 0;
  // Largest first: every host is examined before the targets that may be its fragments.
  std::vector<int> order(targets.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return targets[a].area > targets[b].area; });
  const std::vector<Target> original = targets;  // the tests see the areas as detected
  std::vector<int> hosts;
  std::vector<bool> fragment(targets.size(), false);
  for (int i : order) {
    if (!usable(original[i])) continue;
    const auto host = std::find_if(hosts.begin(), hosts.end(), [&](int h) {
      return is_fragment_of(original[i], original[h], rules);
    });
    if (host == hosts.end()) {
      hosts.push_back(i);
      continue;
    }
    fragment[i] = true;
    if (rules.action == FragmentAction::Merge) merge_into(targets[*host], original[i]);
  }
  std::size_t kept = 0;
  for (std::size_t i = 0; i < targets.size(); ++i)
    if (!fragment[i]) targets[kept++] = targets[i];
  const int removed = static_cast<int>(targets.size() - kept);
  targets.resize(kept);
  return removed;
}

}  // namespace vg::detect
