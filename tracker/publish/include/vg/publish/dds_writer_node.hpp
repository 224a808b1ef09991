#pragma once
// The Vision Graph's DDS output (thesis A.3.2 Writer), on its own thread: publishes every
// sample it receives through a DdsSampleOutput (topic, QoS, publish_ns, invalid samples counted
// in rejected()); a DDS failure ends the node in state Failed. At a stop it still publishes what
// is already queued at its input (e.g. the tracker's final status report). InlineDdsWriter does
// the same on its producer's thread.
#include <string>
#include <vector>

#include "vg/graph/writer.hpp"
#include "vg/publish/dds_sample_output.hpp"
#include "vg/publish/sample_batch.hpp"

namespace vg::publish {

// Item: record::Sample, or SampleBatch (several samples of one frame).
template <class Item>
class BasicDdsWriterNode final : public graph::Writer<Item> {
 public:
  // `participant` must outlive the node. The writers of `announce` are created now, so that
  // subscribers discover them before the first sample; others on first use.
  BasicDdsWriterNode(std::string name, const dds::Participant& participant,
                     const std::vector<dds::TopicKind>& announce = {});

  const PublishCounters& counters() const noexcept { return output_.counters(); }
  // Subscribers matched on one topic (0 for a topic not written yet).
  dds::MatchStatus matched(dds::TopicKind kind) const { return output_.matched(kind); }

 protected:
  void write(const Item& item) override;
  void flush() override;

 private:
  DdsSampleOutput output_;
};

using DdsWriterNode = BasicDdsWriterNode<record::Sample>;
using DdsBatchWriterNode = BasicDdsWriterNode<SampleBatch>;

extern template class BasicDdsWriterNode<record::Sample>;
extern template class BasicDdsWriterNode<SampleBatch>;

}  // namespace vg::publish
