#include "vg/filter/one_euro_pose_filter.hpp"

namespace vg::filter {

OneEuroPoseFilter::OneEuroPoseFilter(OneEuroPoseParams params)
    : params_(params),
      position_(params.position, params.reset_gap_s),
      orientation_(params.orientation, params.reset_gap_s) {}

PoseSample OneEuroPoseFilter::apply(const PoseSample& sample) {
  PoseSample out = sample;
  out.position_m = position_.filter(sample.position_m, sample.stamp_ns);
  out.orientation = orientation_.filter(sample.orientation, sample.stamp_ns);
  if (params_.prediction_s > 0.0) {
    out.position_m += params_.prediction_s * position_.derivative();
    out.orientation =
        (exp_map(params_.prediction_s * orientation_.angular_velocity()) * out.orientation)
            .normalized();
  }
  return out;
}

void OneEuroPoseFilter::reset() {
  position_.reset();
  orientation_.reset();
}

}  // namespace vg::filter
