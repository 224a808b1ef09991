#pragma once
// Fragments of one spot: the faint halo around a bright LED breaks, at the threshold, into
// one- and two-pixel islands beside the spot (and a hot pixel may sit in it). They are not
// lights of their own; left in, they are extra candidates that identification may take for
// the LED itself a few pixels off. remove_fragments drops (or merges) every target that is much
// smaller and dimmer than a neighbour and lies inside that neighbour's halo reach.
#include <vector>

#include "vg/detect/target.hpp"

namespace vg::detect {

enum class FragmentAction {
  Drop,   // the fragment is removed; the host keeps its own centre
  Merge,  // the fragment's pixels join the host: area-weighted centre, area, box, peak
};

struct FragmentRules {
  bool enabled{true};
  // A fragment has at most this share of its host's area (pixels above the threshold) ...
  double max_area_ratio{0.25};
  // ... and of its host's peak (DN): it is the faint edge of the host's halo, where a small
  // bright spot beside a large one (an LED beside a lamp) is a light of its own.
  double max_peak_ratio{0.6};
  // ... and its box comes within reach_radii x the host's equivalent radius (sqrt(area / pi))
  // + reach_px of the host's centre: the halo's reach, which scales with the spot.
  double reach_radii{2.5};
  double reach_px{2.0};
  FragmentAction action{FragmentAction::Drop};
};

// Removes the fragments from `targets` (the others keep their order); returns how many.
// Hosts are the larger targets; a target that is a fragment is never a host. Targets with a
// non-finite centre or no area are left alone. Throws std::invalid_argument on bad rules.
int remove_fragments(std::vector<Target>& targets, const FragmentRules& rules);

// The rules' problem, or an empty string when they are valid.
const char* fragment_rules_problem(const FragmentRules& rules);

}  // namespace vg::detect
