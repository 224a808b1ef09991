#pragma once
// A swappable pose filter (opentrack style): the tracker holds one behind this interface and
// `--filter none|oneeuro` picks the implementation.
#include <string_view>

#include "vg/filter/pose_sample.hpp"

namespace vg::filter {

class PoseFilter {
 public:
  virtual ~PoseFilter() = default;
  // Filters one sample (stamps increasing); the output carries the input's stamp.
  virtual PoseSample apply(const PoseSample& sample) = 0;
  // Forgets the history (call when tracking is lost).
  virtual void reset() = 0;
  [[nodiscard]] virtual std::string_view name() const = 0;
};

}  // namespace vg::filter
