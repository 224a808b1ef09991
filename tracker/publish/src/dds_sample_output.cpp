#include "vg/publish/dds_sample_output.hpp"

#include <string>

#include "vg/record/validate.hpp"

namespace vg::publish {

DdsSampleOutput::DdsSampleOutput(const dds::Participant& participant,
                                 const std::vector<dds::TopicKind>& announce)
    : publisher_(participant) {
  for (dds::TopicKind kind : announce) publisher_.prepare(kind);
}

void DdsSampleOutput::publish(const record::Sample& sample) {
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

}  // namespace vg::publish
