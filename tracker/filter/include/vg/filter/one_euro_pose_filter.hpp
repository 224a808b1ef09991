#pragma once
// One Euro filtering of a pose: position as a 3-vector, orientation on the rotation
// manifold; optionally extrapolated `prediction_s` ahead with the filters' own velocity
// estimates (constant velocity) to compensate a known latency.
#include "vg/filter/one_euro_filter.hpp"
#include "vg/filter/one_euro_rotation_filter.hpp"
#include "vg/filter/pose_filter.hpp"

namespace vg::filter {

struct OneEuroPoseParams {
  OneEuroParams position{kDefaultPositionParams};
  OneEuroParams orientation{kDefaultOrientationParams};
  double prediction_s{0.0};  // 0: no prediction
  double reset_gap_s{kDefaultResetGapS};
};

class OneEuroPoseFilter final : public PoseFilter {
 public:
  explicit OneEuroPoseFilter(OneEuroPoseParams params = {});
  PoseSample apply(const PoseSample& sample) override;
  void reset() override;
  [[nodiscard]] std::string_view name() const override { return "oneeuro"; }
  [[nodiscard]] const OneEuroPoseParams& params() const { return params_; }

 private:
  OneEuroPoseParams params_;
  OneEuroVector3Filter position_;
  OneEuroRotationFilter orientation_;
};

}  // namespace vg::filter
