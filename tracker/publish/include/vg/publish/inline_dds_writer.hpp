#pragma once
// A DDS output that publishes on its producer's thread: connected to an output port like a
// buffer, it publishes each item inside push() (through a DdsSampleOutput: topic, QoS,
// publish_ns, invalid samples counted), so a pose leaves the process without a thread
// hand-over. A queue and a DdsWriterNode cost one wake-up of a sleeping thread more per frame
// (tens of microseconds, and most of the tail when the cores are busy); use those where the
// producer must never wait for DDS. It has no readers (connect_reader() throws); a DDS failure
// throws dds::DdsError on the producer's thread, which fails the producing node.
#include <atomic>
#include <memory>
#include <mutex>
#include <stop_token>
#include <string>
#include <vector>

#include "vg/graph/buffer.hpp"
#include "vg/publish/dds_sample_output.hpp"
#include "vg/publish/sample_batch.hpp"

namespace vg::publish {

// Item: record::Sample, or SampleBatch (several samples of one frame).
template <class Item>
class BasicInlineDdsWriter final : public graph::Buffer<Item> {
 public:
  // `participant` must outlive the writer; `announce` as DdsSampleOutput.
  BasicInlineDdsWriter(std::string name, const dds::Participant& participant,
                       const std::vector<dds::TopicKind>& announce = {});

  void add_producer() override;
  // Publishes now; false once closed.
  bool push(graph::Item<Item> item, std::stop_token st = {}) override;
  using graph::Buffer<Item>::push;
  void close_producer() override;
  void close() override;
  bool closed() const override;
  std::unique_ptr<graph::Reader<Item>> connect_reader() override;
  std::size_t size() const override { return 0; }

  const PublishCounters& counters() const noexcept { return output_.counters(); }
  dds::MatchStatus matched(dds::TopicKind kind) const { return output_.matched(kind); }

 private:
  std::mutex m_;  // publishing and closing (several producers may push)
  DdsSampleOutput output_;
  int producers_{0};
  bool had_producer_{false};
  std::atomic<bool> closed_{false};
};

using InlineDdsWriter = BasicInlineDdsWriter<record::Sample>;
using InlineDdsBatchWriter = BasicInlineDdsWriter<SampleBatch>;

extern template class BasicInlineDdsWriter<record::Sample>;
extern template class BasicInlineDdsWriter<SampleBatch>;

}  // namespace vg::publish
