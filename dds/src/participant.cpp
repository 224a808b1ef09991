#include "vg/dds/participant.hpp"

#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>

#include "qos_mismatch_log.hpp"
#include "vg/dds/error.hpp"

namespace vg::dds {
namespace {

constexpr const char* kExplicitConfiguration = "explicit configuration";

std::string uri_for_messages() {
  const char* uri = std::getenv("CYCLONEDDS_URI");
  return uri ? std::string("CYCLONEDDS_URI=") + uri : std::string("CYCLONEDDS_URI unset");
}

bool is_blank_stream(std::istream& in) {
  char buf[4096];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    const std::string_view chunk(buf, static_cast<std::size_t>(in.gcount()));
    if (chunk.find_first_not_of(" \t\r\n") != std::string_view::npos) return false;
  }
  return true;
}

// Cyclone DDS takes an empty or blank configuration file as "no settings" and starts with its
// defaults (multicast on the first interface that has it), not the network the file was meant
// to give: refused here. Other broken files Cyclone refuses itself. `uri` is Cyclone's list,
// comma-separated, each entry a file (file:// or a path) or inline XML.
void refuse_blank_config_files(const std::string& uri, const std::string& origin) {
  std::size_t begin = 0;
  while (begin <= uri.size()) {
    std::size_t end = uri.find(',', begin);
    if (end == std::string::npos) end = uri.size();
    std::string entry = uri.substr(begin, end - begin);
    begin = end + 1;
    const auto first = entry.find_first_not_of(" \t\r\n");
    if (first == std::string::npos || entry[first] == '<') continue;
    entry = entry.substr(first, entry.find_last_not_of(" \t\r\n") - first + 1);
    if (entry.rfind("file://", 0) == 0) entry.erase(0, 7);
    std::ifstream in(entry, std::ios::binary);
    if (!in) continue;  // Cyclone names a file it cannot open
    if (is_blank_stream(in)) {
      throw ConfigError("DDS configuration file " + entry + " (" + origin +
                            ") is empty: Cyclone DDS would start with its defaults "
                            "(multicast on the first interface) instead of the configuration "
                            "meant",
                        DDS_RETCODE_BAD_PARAMETER);
    }
  }
}

void refuse_blank_config_files_of_environment() {
  if (const char* uri = std::getenv("CYCLONEDDS_URI"))
    refuse_blank_config_files(uri, uri_for_messages());
}

dds_entity_t create_participant(dds_domainid_t domain, const std::string& config_text,
                                detail::QosMismatchLog& mismatches) {
  if (config_text != kExplicitConfiguration) refuse_blank_config_files_of_environment();
  dds_listener_t* listener = mismatches.make_listener();
  const dds_entity_t p = dds_create_participant(domain, nullptr, listener);
  dds_delete_listener(listener);  // the participant keeps its own copy
  if (p < 0) {
    throw ConfigError("cannot create a DDS participant on domain " + std::to_string(domain) + " (" +
                          config_text + "): " + dds_strretcode(p),
                      p);
  }
  return p;
}

}  // namespace

dds_domainid_t domain_from_env(dds_domainid_t fallback) {
  for (const char* name : {"VG_DOMAIN", "VG_TEST_DOMAIN"}) {
    const char* text = std::getenv(name);
    if (!text || !*text) continue;
    const std::string_view sv(text);
    unsigned value = 0;
    const auto [end, ec] = std::from_chars(sv.data(), sv.data() + sv.size(), value);
    if (ec != std::errc() || end != sv.data() + sv.size() || value > 232) {
      throw std::invalid_argument(std::string(name) + "=\"" + text +
                                  "\" is not a DDS domain id (0..232)");
    }
    return static_cast<dds_domainid_t>(value);
  }
  return fallback;
}

dds_domainid_t domain_or_env(int chosen) {
  if (chosen > 232) {
    throw std::invalid_argument(std::to_string(chosen) + " is not a DDS domain id (0..232)");
  }
  return chosen >= 0 ? static_cast<dds_domainid_t>(chosen) : domain_from_env(0);
}

Participant::Participant(dds_domainid_t domain)
    : mismatches_(std::make_unique<detail::QosMismatchLog>()),
      participant_(create_participant(domain, uri_for_messages(), *mismatches_)),
      domain_id_(domain) {}

Participant::Participant(Entity domain, dds_domainid_t id)
    : mismatches_(std::make_unique<detail::QosMismatchLog>()),
      domain_(std::move(domain)),
      participant_(create_participant(id, kExplicitConfiguration, *mismatches_)),
      domain_id_(id) {}

Participant::~Participant() = default;
Participant::Participant(Participant&&) noexcept = default;
Participant& Participant::operator=(Participant&& other) noexcept {
  if (this != &other) {
    participant_.reset();  // no listener call after this: the old log can go
    domain_.reset();
    mismatches_ = std::move(other.mismatches_);
    domain_ = std::move(other.domain_);
    participant_ = std::move(other.participant_);
    domain_id_ = other.domain_id_;
  }
  return *this;
}

std::vector<QosMismatch> Participant::take_qos_mismatches() const {
  if (!mismatches_) return {};  // moved from
  return mismatches_->take(participant_.get());
}

Participant Participant::with_config_xml(dds_domainid_t domain, std::string_view xml) {
  const std::string config(xml);
  const dds_entity_t d = dds_create_domain(domain, config.c_str());
  if (d == DDS_RETCODE_PRECONDITION_NOT_MET) {
    throw ConfigError("DDS domain " + std::to_string(domain) +
                          " already exists in this process; it cannot get another configuration",
                      d);
  }
  if (d < 0) {
    throw ConfigError("Cyclone DDS rejected the configuration for domain " +
                          std::to_string(domain) + ": " + dds_strretcode(d),
                      d);
  }
  return Participant(Entity(d), domain);
}

Participant Participant::with_config_file(dds_domainid_t domain, const std::filesystem::path& xml) {
  std::ifstream in(xml);
  if (!in) {
    throw ConfigError("cannot read DDS configuration file " + xml.string(),
                      DDS_RETCODE_BAD_PARAMETER);
  }
  const std::string uri = "file://" + std::filesystem::absolute(xml).string();
  refuse_blank_config_files(uri, "given explicitly");
  try {
    return with_config_xml(domain, uri);
  } catch (const ConfigError& e) {
    throw ConfigError("DDS configuration file " + xml.string() + " failed to load: " + e.what(),
                      e.code());
  }
}

}  // namespace vg::dds

// Here rather than in a file of its own: libtsan defines a weak default, so only an object
// the program pulls in anyway (every DDS user makes a Participant) can override it.
// Under ThreadSanitizer only: Cyclone DDS (libddsc) is not instrumented and synchronises its
// threads with its own atomics, which TSan cannot see, so it reports races between Cyclone's
// internal threads (e.g. "gc" freeing what "tev" sent). Those reports are about the library,
// not about us: interceptors called from libddsc are ignored. Our own code (also listener
// callbacks running on Cyclone threads) stays fully checked.
#if defined(__SANITIZE_THREAD__)
extern "C" const char* __tsan_default_suppressions() { return "called_from_lib:libddsc.so\n"; }
#endif
