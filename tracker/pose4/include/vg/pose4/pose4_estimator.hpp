#pragma once
// Picks the two LEDs among the detected spots and solves the 4-DOF pose with a model. Lost
// when fewer than two plausible LEDs are seen, or more and neither the expected pair nor a
// dominant pair picks exactly one (docs/pose4.md "More spots than LEDs"): it never guesses.
#include <array>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "vg/detect/target.hpp"
#include "vg/pose4/device.hpp"
#include "vg/pose4/pose4.hpp"
#include "vg/pose4/pose4_model.hpp"

namespace vg::pose4 {

// What makes a spot, and a pair of spots, plausibly the device's two LEDs.
struct PlausibilityRules {
  double min_area_px{1};
  double max_area_px{20000};
  double min_peak{0};
  double max_area_ratio{4.0};  // similar size (a marked-by-area LED must stay below this)
  double max_peak_ratio{3.0};  // similar brightness (likewise for a brighter marked LED)
  double min_depth_m{0.10};    // the pair's depth, as the model solves it, must lie in range
  double max_depth_m{5.0};
  // When the device's LED diameter is known: a spot may not look larger than that LED would at
  // the pair's depth, by more than this factor plus the blur allowance (a lamp is not an LED).
  double max_size_ratio{1.5};
  double size_allowance_px{3.0};
  int max_spots{64};  // more candidate spots than this: lost (too many), not a search
  // More than two plausible LEDs (a hot pixel pair, a reflection, another light): the pair
  // is still chosen when exactly one plausible pair has both spots at least this many times
  // larger (area) than every other candidate spot: the device's LEDs beside hot pixels or
  // halo remains. 0: off.
  double dominance_ratio{3.0};
};

// Where the two LEDs are expected in this frame (the last pair moved on by its motion), and
// how far from there each may be: with more than two plausible LEDs, the one plausible pair
// with a spot within reach of each expected position is the device.
struct ExpectedPair {
  std::array<cv::Point2d, 2> centre;
  double reach_px{0};
};

class Pose4Estimator {
 public:
  // Throws std::invalid_argument when model is null or the rules are inconsistent.
  Pose4Estimator(std::shared_ptr<const Pose4Model> model, Device4 device,
                 PlausibilityRules rules = {});

  Result estimate(std::span<const detect::Target> spots,
                  const std::optional<ExpectedPair>& expected = std::nullopt) const;

  const Device4& device() const { return device_; }
  const PlausibilityRules& rules() const { return rules_; }

 private:
  bool plausible_spot(const detect::Target& s) const;
  std::optional<Pose4> plausible_pair(const detect::Target& a, const detect::Target& b) const;
  struct Pair {
    int first, second;
    Pose4 pose;
  };
  // The one pair to take among several plausible ones (expected, else dominant), or none.
  std::optional<Pair> choose(std::span<const detect::Target> spots, const std::vector<int>& cand,
                             const std::vector<Pair>& pairs,
                             const std::optional<ExpectedPair>& expected) const;

  std::shared_ptr<const Pose4Model> model_;
  Device4 device_;
  PlausibilityRules rules_;
};

}  // namespace vg::pose4
