#include "vg/filter/none_pose_filter.hpp"

namespace vg::filter {

PoseSample NonePoseFilter::apply(const PoseSample& sample) {
  PoseSample out = sample;
  out.orientation.normalize();
  return out;
}

}  // namespace vg::filter
