#pragma once
// The once-a-second status of one device: one line on stderr and a sample on vg/status.
#include <string>

#include "vg/record/samples.hpp"

namespace vg::app {

// "[mouse6d] in 60 (60.0/s) processed 60 | algo 910 Hz, 1.10 ms | latency 1.4 ms (max 2.0) |
// tracking 58 lost 2"
std::string format_status_line(const record::StatusSample& s, double latency_max_us,
                               std::uint64_t tracking, std::uint64_t lost);

}  // namespace vg::app
