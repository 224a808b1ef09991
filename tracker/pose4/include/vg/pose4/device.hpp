#pragma once
// The 4-DOF device (docs/design.md 4): LEDs A (-50, 0, 0) mm and B (+50, 0, 0) mm, position at
// their midpoint. One LED may be marked (brighter or larger, thesis 4.5.6) so that roll covers
// (-180, 180] instead of (-90, 90].
#include <string>

namespace vg::pose4 {

enum class MarkedLed { None, A, B };
enum class MarkCue { Peak, Area };  // the marked LED is the brighter / the larger spot

struct Device4 {
  double baseline_m{0.100};
  MarkedLed marked{MarkedLed::None};
  MarkCue cue{MarkCue::Peak};
  double min_mark_ratio{1.3};  // the marked spot's cue must exceed the other's by this factor
  // LED emitter diameter (m), 0 = unknown. When known and the spots are resolved, the apparent
  // spot size gives a second depth estimate, independent of the baseline: their disagreement
  // reveals tilt (the thesis assumes the device perpendicular to the optical axis).
  double led_diameter_m{0};
};

// A 4-DOF device file (YAML map): name, baseline_mm (100), marked (none | A | B), cue (peak |
// area), led_diameter_mm (0 = unknown). Throws std::invalid_argument naming the file and the
// key (unreadable file, not YAML, unknown or repeated key, wrong type, value out of range).
Device4 load_device4(const std::string& path);

}  // namespace vg::pose4
