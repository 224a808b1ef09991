#include "vg/pose6/pattern.hpp"

#include <string>

namespace vg::pose6 {

PatternGeometry PatternGeometry::default_pattern() {
  PatternGeometry p;
  auto set = [&p](Led led, double x_mm, double y_mm) {
    p.position_m[static_cast<std::size_t>(index_of(led))] = {x_mm * 1e-3, y_mm * 1e-3};
  };
  set(Led::L1, -25, -18);
  set(Led::L2, -40, -30);
  set(Led::L3, 40, -30);
  set(Led::L4, 40, 30);
  set(Led::L5, -40, 30);
  set(Led::Lt, 18, 0);
  return p;
}

Expected<Correspondences> correspondences(const PatternGeometry& pattern,
                                          const LedObservations& seen, bool with_interior) {
  Correspondences c;
  for (Led led : kCornerLeds) {
    if (!seen[led])
      return Failure{"corner LED L" + std::to_string(index_of(led) + 1) + " not seen"};
    c.model.push_back(pattern[led]);
    c.image.push_back(*seen[led]);
  }
  if (with_interior) {
    for (Led led : {Led::L1, Led::Lt}) {
      if (seen[led]) {
        c.model.push_back(pattern[led]);
        c.image.push_back(*seen[led]);
      }
    }
  }
  return c;
}

}  // namespace vg::pose6
