#pragma once
// Collects the incompatible-QoS events of every reader and writer of one participant (a
// listener on the participant: its children inherit it) and, when asked, names the remote
// endpoints they concern from the discovery data (the DCPSPublication / DCPSSubscription
// built-in topics).
#include <mutex>
#include <vector>

#include <dds/dds.h>

#include "vg/dds/entity.hpp"
#include "vg/dds/status.hpp"

namespace vg::dds::detail {

class QosMismatchLog {
 public:
  QosMismatchLog();
  ~QosMismatchLog();
  QosMismatchLog(const QosMismatchLog&) = delete;
  QosMismatchLog& operator=(const QosMismatchLog&) = delete;

  // A listener for dds_create_participant; the caller deletes it after creating.
  dds_listener_t* make_listener();
  // Every event since the last call, one per endpoint (the newest), with the remotes named.
  std::vector<QosMismatch> take(dds_entity_t participant);

  // Called on Cyclone's threads.
  void note(QosMismatch::Side side, dds_entity_t entity, std::uint32_t total_count,
            dds_qos_policy_id_t policy);

 private:
  struct Event {
    QosMismatch::Side side;
    dds_entity_t entity;
    std::uint32_t total_count;
    dds_qos_policy_id_t policy;
  };
  QosMismatch resolve(dds_entity_t participant, const Event& e);
  std::mutex m_;  // pending_, shared with the listener
  std::vector<Event> pending_;
  std::mutex take_m_;  // take() from several threads
  // Built-in readers of the discovered publications and subscriptions, made on first need.
  Entity publications_;
  Entity subscriptions_;
};

}  // namespace vg::dds::detail
