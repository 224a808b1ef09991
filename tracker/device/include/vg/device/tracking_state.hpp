#pragma once
// The device processors report the tracker-wide tracking state (vg/core/tracking_state.hpp).
#include "vg/core/tracking_state.hpp"

namespace vg::device {

using vg::to_string;
using vg::TrackingState;

}  // namespace vg::device
