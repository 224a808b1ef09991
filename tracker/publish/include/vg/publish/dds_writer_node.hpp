#pragma once
// The Vision Graph's DDS output (thesis A.3.2 Writer): publishes every sample it receives on
// its topic (docs/design.md 5) with the topic's QoS profile, stamping publish_ns when it is 0.
// An invalid sample (NaN, absurd value) is not published: it is counted (rejected()) and the
// node goes on; a DDS failure ends the node in state Failed. At a stop it still publishes what
// is already queued at its input (e.g. the tracker's final status report).
#include <initializer_list>
#include <string>

#include "vg/dds/participant.hpp"
#include "vg/dds/qos.hpp"
#include "vg/dds/sample_publisher.hpp"
#include "vg/graph/writer.hpp"
#include "vg/publish/publish_counters.hpp"
#include "vg/publish/sample_batch.hpp"

namespace vg::publish {

// Item: record::Sample, or SampleBatch (several samples of one frame).
template <class Item>
class BasicDdsWriterNode final : public graph::Writer<Item> {
 public:
  // `participant` must outlive the node. The writers of `announce` are created now, so that
  // subscribers discover them before the first sample; others on first use.
  BasicDdsWriterNode(std::string name, const dds::Participant& participant,
                     std::initializer_list<dds::TopicKind> announce = {});

  const PublishCounters& counters() const noexcept { return counters_; }
  // Subscribers matched on one topic (0 for a topic not written yet).
  dds::MatchStatus matched(dds::TopicKind kind) const {
    return publisher_.publication_matched(kind);
  }

 protected:
  void write(const Item& item) override;
  void flush() override;

 private:
  void publish_one(const record::Sample& sample);
  dds::SamplePublisher publisher_;
  PublishCounters counters_;
};

using DdsWriterNode = BasicDdsWriterNode<record::Sample>;
using DdsBatchWriterNode = BasicDdsWriterNode<SampleBatch>;

extern template class BasicDdsWriterNode<record::Sample>;
extern template class BasicDdsWriterNode<SampleBatch>;

}  // namespace vg::publish
