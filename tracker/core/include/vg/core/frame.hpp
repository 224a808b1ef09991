#pragma once
// A captured image with the stamps that travel with it through the graph.
#include <cstdint>
#include <string>

#include <opencv2/core/mat.hpp>

#include "vg/core/clock.hpp"

namespace vg {

struct Frame {
  cv::Mat image;          // 8-bit single channel (CV_8UC1) once it leaves a grabber
  std::int64_t index{0};  // 0-based input frame index
  Nanos capture_ns{0};    // capture stamp (driver buffer stamp for V4L2), monotonic ns
  std::string source;     // where it came from, for messages
};

}  // namespace vg
