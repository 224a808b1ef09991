#pragma once
// vg-fuse's conversions between the record's samples (vg/observation6 in, vg/pose6 out) and the
// fusion library's values.
#include <string>

#include "vg/fusion/fuser.hpp"
#include "vg/record/samples.hpp"

namespace vg::fusion::app {

Observation observation_of(const record::Observation6Sample& s);

// The fused pose as a vg/pose6 sample of `device` in the rig's frame (not tracking: no pose).
record::Pose6Sample pose6_of(const FusedPose& f, const std::string& device);

// "cam0+cam1", "none" when empty.
std::string camera_list(const std::vector<std::string>& cameras);

}  // namespace vg::fusion::app
