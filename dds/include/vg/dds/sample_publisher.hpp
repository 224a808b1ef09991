#pragma once
// Publishes vg::record samples on their topics: converts (rejecting invalid samples), stamps
// publish_ns when the caller left it 0, and creates each topic's writer on first use.
// Thread-safe: statuses may be polled while another thread publishes.
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>

#include "vg/dds/participant.hpp"
#include "vg/dds/writer.hpp"
#include "vg/record/samples.hpp"
#include "vg/record/validate.hpp"

namespace vg::dds {

class SamplePublisher {
 public:
  explicit SamplePublisher(const Participant& participant);
  ~SamplePublisher();
  SamplePublisher(SamplePublisher&&) noexcept;
  SamplePublisher& operator=(SamplePublisher&&) noexcept;

  // Throws record::InvalidSample (nothing sent) or DdsError.
  void publish(const record::Sample& sample);

  // Creates the writer of `kind` now (e.g. so discovery happens before the first sample).
  void prepare(TopicKind kind);
  // The writer of `kind`, if created: for statuses and wait_for_readers.
  MatchStatus publication_matched(TopicKind kind) const;
  bool wait_for_readers(TopicKind kind, std::uint32_t count, std::chrono::milliseconds timeout);

 private:
  struct Writers;
  const Participant* participant_;
  std::unique_ptr<Writers> writers_;
};

}  // namespace vg::dds
