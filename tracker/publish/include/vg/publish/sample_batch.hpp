#pragma once
// What a processor emits for one frame when it has more than one sample to say (e.g. a pose
// and a trigger edge): the samples in publication order.
#include <type_traits>
#include <vector>

#include "vg/record/samples.hpp"

namespace vg::publish {

using SampleBatch = std::vector<record::Sample>;

// Calls f(sample) for the one sample, or for each sample of a batch in order.
template <class Item, class F>
void for_each_sample(const Item& item, F&& f) {
  if constexpr (std::is_same_v<Item, SampleBatch>) {
    for (const auto& s : item) f(s);
  } else {
    f(item);
  }
}

}  // namespace vg::publish
