#include "vg/dds/untyped_writer.hpp"

#include <thread>

#include "vg/dds/error.hpp"

namespace vg::dds {

UntypedWriter::UntypedWriter(dds_entity_t participant, dds_entity_t topic, std::string topic_name,
                             const QosProfile& qos)
    : topic_name_(std::move(topic_name)),
      writer_(check(dds_create_writer(participant, topic, Qos(qos).get(), nullptr),
                    "dds_create_writer(" + topic_name_ + ")")) {}

void UntypedWriter::write(const void* sample) {
  const dds_return_t rc = dds_write(writer_.get(), sample);
  if (rc < 0) check(rc, "dds_write(" + topic_name_ + ")");
}

MatchStatus UntypedWriter::publication_matched() const {
  dds_publication_matched_status_t st{};
  check(dds_get_publication_matched_status(writer_.get(), &st),
        "dds_get_publication_matched_status(" + topic_name_ + ")");
  return {st.current_count, st.current_count_change, st.total_count};
}

IncompatibleQos UntypedWriter::offered_incompatible_qos() const {
  dds_offered_incompatible_qos_status_t st{};
  check(dds_get_offered_incompatible_qos_status(writer_.get(), &st),
        "dds_get_offered_incompatible_qos_status(" + topic_name_ + ")");
  return {st.total_count, st.total_count_change,
          std::string(qos_policy_name(static_cast<dds_qos_policy_id_t>(st.last_policy_id)))};
}

bool UntypedWriter::wait_for_readers(std::uint32_t count, std::chrono::milliseconds timeout) const {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    dds_publication_matched_status_t st{};
    check(dds_get_publication_matched_status(writer_.get(), &st),
          "dds_get_publication_matched_status(" + topic_name_ + ")");
    if (st.current_count >= count) return true;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

}  // namespace vg::dds
