#include "vg/publish/jsonl_recorder_node.hpp"

#include <string>

#include "vg/record/jsonl_codec.hpp"
#include "vg/record/validate.hpp"

namespace vg::publish {

template <class Item>
BasicJsonlRecorderNode<Item>::BasicJsonlRecorderNode(std::string name,
                                                     const std::filesystem::path& path)
    : graph::Writer<Item>(std::move(name)), writer_(path) {}

template <class Item>
void BasicJsonlRecorderNode<Item>::record_one(const record::Sample& sample) {
  try {
    writer_.write(sample);
    counters_.count_published();
  } catch (const record::JsonlError& e) {  // an invalid sample; I/O errors propagate
    counters_.count_rejected(e.what());
  }
}

template <class Item>
void BasicJsonlRecorderNode<Item>::write(const Item& item) {
  if constexpr (std::is_same_v<Item, SampleBatch>) {
    for (const auto& s : item) record_one(s);
  } else {
    record_one(item);
  }
}

template class BasicJsonlRecorderNode<record::Sample>;
template class BasicJsonlRecorderNode<SampleBatch>;

}  // namespace vg::publish
