#include "vg/publish/inline_dds_writer.hpp"

#include <stdexcept>

namespace vg::publish {

template <class Item>
BasicInlineDdsWriter<Item>::BasicInlineDdsWriter(std::string name,
                                                 const dds::Participant& participant,
                                                 const std::vector<dds::TopicKind>& announce)
    : graph::Buffer<Item>(std::move(name)), output_(participant, announce) {}

template <class Item>
void BasicInlineDdsWriter<Item>::add_producer() {
  std::lock_guard l(m_);
  ++producers_;
  had_producer_ = true;
}

template <class Item>
bool BasicInlineDdsWriter<Item>::push(graph::Item<Item> item, std::stop_token) {
  std::lock_guard l(m_);
  if (closed_.load() || !item) return false;
  for_each_sample(*item, [this](const record::Sample& s) { output_.publish(s); });
  return true;
}

template <class Item>
void BasicInlineDdsWriter<Item>::close_producer() {
  std::lock_guard l(m_);
  if (producers_ > 0) --producers_;
  if (producers_ == 0 || !had_producer_) closed_ = true;
}

template <class Item>
void BasicInlineDdsWriter<Item>::close() {
  std::lock_guard l(m_);
  closed_ = true;
}

template <class Item>
bool BasicInlineDdsWriter<Item>::closed() const {
  return closed_.load();
}

template <class Item>
std::unique_ptr<graph::Reader<Item>> BasicInlineDdsWriter<Item>::connect_reader() {
  throw std::logic_error(this->name() + ": an inline DDS writer has no readers");
}

template class BasicInlineDdsWriter<record::Sample>;
template class BasicInlineDdsWriter<SampleBatch>;

}  // namespace vg::publish
