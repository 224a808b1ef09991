#pragma once
// The "none" filter: passes samples through unchanged (the orientation normalised).
#include "vg/filter/pose_filter.hpp"

namespace vg::filter {

class NonePoseFilter final : public PoseFilter {
 public:
  PoseSample apply(const PoseSample& sample) override;
  void reset() override {}
  [[nodiscard]] std::string_view name() const override { return "none"; }
};

}  // namespace vg::filter
