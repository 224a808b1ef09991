#pragma once
// A click by dwelling: the cursor stays within a radius for a time. Fires once per dwell; the
// cursor must leave the radius to arm it again. Times are sample capture stamps (ns), so a
// replayed record clicks exactly where the live session did.
#include <cstdint>
#include <optional>

namespace vg::input {

class DwellDetector {
 public:
  DwellDetector(double dwell_s, double radius_px) : dwell_s_(dwell_s), radius_px_(radius_px) {}

  // True when this update completes a dwell. A dwell time of 0 disables the detector.
  bool update(double x_px, double y_px, std::int64_t stamp_ns);
  // The cursor disappeared: forget the anchor.
  void reset();

 private:
  double dwell_s_;
  double radius_px_;
  std::optional<double> anchor_x_, anchor_y_;
  std::int64_t anchor_ns_{0};
  bool fired_{false};
};

}  // namespace vg::input
