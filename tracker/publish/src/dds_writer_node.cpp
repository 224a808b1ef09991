#include "vg/publish/dds_writer_node.hpp"

#include <string>

#include "vg/record/validate.hpp"

namespace vg::publish {

template <class Item>
BasicDdsWriterNode<Item>::BasicDdsWriterNode(std::string name, const dds::Participant& participant,
                                             std::initializer_list<dds::TopicKind> announce)
    : graph::Writer<Item>(std::move(name)), publisher_(participant) {
  for (dds::TopicKind kind : announce) publisher_.prepare(kind);
}

template <class Item>
void BasicDdsWriterNode<Item>::publish_one(const record::Sample& sample) {
  try {
    publisher_.publish(sample);
    counters_.count_published();
  } catch (const record::InvalidSample& e) {
    counters_.count_rejected(
        std::string(record::topic_of(sample)) + " frame " +
        std::to_string(std::visit([](const auto& s) { return s.header.frame; }, sample)) + ": " +
        e.what());
  }
}

template <class Item>
void BasicDdsWriterNode<Item>::write(const Item& item) {
  for_each_sample(item, [this](const record::Sample& s) { publish_one(s); });
}

template <class Item>
void BasicDdsWriterNode<Item>::flush() {
  while (graph::Item<Item> item = this->input.try_next()) write(*item);
}

template class BasicDdsWriterNode<record::Sample>;
template class BasicDdsWriterNode<SampleBatch>;

}  // namespace vg::publish
