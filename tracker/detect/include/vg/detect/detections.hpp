#pragma once
// What one detect() call returns. The targets live in the detector and stay valid until its
// next detect() call (no allocation per frame once the buffers have grown).
#include <cstddef>
#include <span>
#include <string_view>

#include "vg/detect/target.hpp"

namespace vg::detect {

enum class DetectStatus {
  ok,
  bad_input,  // empty image, not CV_8UC1, or a search area outside the image: no targets
};

struct Detections {
  std::span<const Target> targets;
  std::size_t found{0};  // targets that passed the filters, before the max_targets cap
  bool capped{false};    // found > targets.size()
  DetectStatus status{DetectStatus::ok};
  std::string_view message;  // why, when status != ok (a static string)

  [[nodiscard]] bool ok() const noexcept { return status == DetectStatus::ok; }
};

}  // namespace vg::detect
