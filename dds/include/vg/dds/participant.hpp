#pragma once
// A domain participant. By default the domain's configuration comes from CYCLONEDDS_URI
// (the project's loopback config, config/cyclonedds-loopback.xml); with_config_file() and
// with_config_xml() create the domain from an explicit configuration instead.
#include <filesystem>
#include <memory>
#include <string_view>
#include <vector>

#include <dds/dds.h>

#include "vg/dds/entity.hpp"
#include "vg/dds/status.hpp"

namespace vg::dds {

namespace detail {
class QosMismatchLog;
}

// The domain id from the environment: VG_DOMAIN, else VG_TEST_DOMAIN, else fallback.
// Throws std::invalid_argument when the variable is set but not a number in [0, 232].
dds_domainid_t domain_from_env(dds_domainid_t fallback = 0);
// A tool's --domain: `chosen` when given (0..232; negative: not given), else domain_from_env(0).
dds_domainid_t domain_or_env(int chosen);

class Participant {
 public:
  // Throws ConfigError (naming CYCLONEDDS_URI) when the domain cannot be created.
  explicit Participant(dds_domainid_t domain);

  // Creates domain `domain` in this process from an XML file. Throws ConfigError with the
  // path when the file cannot be read or Cyclone rejects it, or when the domain already
  // exists in this process (it can have only one configuration).
  static Participant with_config_file(dds_domainid_t domain, const std::filesystem::path& xml);
  static Participant with_config_xml(dds_domainid_t domain, std::string_view xml);

  ~Participant();
  Participant(Participant&&) noexcept;
  Participant& operator=(Participant&&) noexcept;

  // The incompatible-QoS events of this participant's readers and writers since the last call
  // (one per endpoint, the newest), with the unmatched remote endpoints of the topic named.
  // A reader created with its own on_requested_incompatible_qos callback reports there
  // instead. Thread-safe.
  std::vector<QosMismatch> take_qos_mismatches() const;

  dds_entity_t handle() const noexcept { return participant_.get(); }
  dds_domainid_t domain_id() const noexcept { return domain_id_; }

 private:
  Participant(Entity domain, dds_domainid_t id);
  std::unique_ptr<detail::QosMismatchLog> mismatches_;  // the participant's listener argument
  Entity domain_;       // set only when this object created the domain
  Entity participant_;  // declared after domain_: deleted first
  dds_domainid_t domain_id_{0};
};

}  // namespace vg::dds
