#pragma once
// Publishing samples on their DDS topics (docs/design.md 5) and counting them: what the DDS
// writer node and the inline DDS writer share. publish_ns is stamped when it is 0; an invalid
// sample (NaN, absurd value) is counted (rejected()) and not published; a DDS failure throws
// dds::DdsError.
#include <vector>

#include "vg/dds/participant.hpp"
#include "vg/dds/qos.hpp"
#include "vg/dds/sample_publisher.hpp"
#include "vg/publish/publish_counters.hpp"
#include "vg/record/samples.hpp"

namespace vg::publish {

class DdsSampleOutput {
 public:
  // `participant` must outlive the output. The writers of `announce` are created now, so that
  // subscribers discover them before the first sample; others on first use.
  DdsSampleOutput(const dds::Participant& participant, const std::vector<dds::TopicKind>& announce);

  void publish(const record::Sample& sample);
  const PublishCounters& counters() const noexcept { return counters_; }
  dds::MatchStatus matched(dds::TopicKind kind) const {
    return publisher_.publication_matched(kind);
  }

 private:
  dds::SamplePublisher publisher_;
  PublishCounters counters_;
};

}  // namespace vg::publish
