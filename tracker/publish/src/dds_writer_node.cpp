#include "vg/publish/dds_writer_node.hpp"

namespace vg::publish {

template <class Item>
BasicDdsWriterNode<Item>::BasicDdsWriterNode(std::string name, const dds::Participant& participant,
                                             const std::vector<dds::TopicKind>& announce)
    : graph::Writer<Item>(std::move(name)), output_(participant, announce) {}

template <class Item>
void BasicDdsWriterNode<Item>::write(const Item& item) {
  for_each_sample(item, [this](const record::Sample& s) { output_.publish(s); });
}

template <class Item>
void BasicDdsWriterNode<Item>::flush() {
  while (graph::Item<Item> item = this->input.try_next()) write(*item);
}

template class BasicDdsWriterNode<record::Sample>;
template class BasicDdsWriterNode<SampleBatch>;

}  // namespace vg::publish
