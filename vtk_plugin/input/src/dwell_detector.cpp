#include "vg/input/dwell_detector.hpp"

#include <cmath>

namespace vg::input {

bool DwellDetector::update(double x_px, double y_px, std::int64_t stamp_ns) {
  if (dwell_s_ <= 0) return false;
  if (!anchor_x_ || std::hypot(x_px - *anchor_x_, y_px - *anchor_y_) > radius_px_) {
    anchor_x_ = x_px;
    anchor_y_ = y_px;
    anchor_ns_ = stamp_ns;
    fired_ = false;
    return false;
  }
  if (!fired_ && static_cast<double>(stamp_ns - anchor_ns_) * 1e-9 >= dwell_s_) {
    fired_ = true;
    return true;
  }
  return false;
}

void DwellDetector::reset() {
  anchor_x_.reset();
  anchor_y_.reset();
  fired_ = false;
}

}  // namespace vg::input
