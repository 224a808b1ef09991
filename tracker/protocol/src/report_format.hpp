#pragma once
// Number formatting shared by the protocol's Markdown reports.
#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

namespace vg::protocol::report {

// Fixed-point with `digits` decimals; "n/a" for NaN or infinity (a figure that was not measured).
inline std::string fmt(double v, int digits) {
  if (!std::isfinite(v)) return "n/a";
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << v;
  return os.str();
}

}  // namespace vg::protocol::report
