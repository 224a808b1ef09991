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
void BasicJsonlRecorderNode<Item>::append(const record::Sample& sample) {
  std::lock_guard lock(mutex_);
  try {
    writer_.write(sample);
    counters_.count_published();
  } catch (const record::JsonlError& e) {  // an invalid sample; I/O errors propagate
    counters_.count_rejected(e.what());
  }
}

template <class Item>
void BasicJsonlRecorderNode<Item>::write(const Item& item) {
  for_each_sample(item, [this](const record::Sample& s) { append(s); });
}

template <class Item>
void BasicJsonlRecorderNode<Item>::flush() {
  while (graph::Item<Item> item = this->input.try_next()) write(*item);
}

template class BasicJsonlRecorderNode<record::Sample>;
template class BasicJsonlRecorderNode<SampleBatch>;

}  // namespace vg::publish
