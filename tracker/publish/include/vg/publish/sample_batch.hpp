#pragma once
// What a processor emits for one frame when it has more than one sample to say (e.g. a pose
// and a trigger edge): the samples in publication order.
#include <vector>

#include "vg/record/samples.hpp"

namespace vg::publish {

using SampleBatch = std::vector<record::Sample>;

}  // namespace vg::publish
