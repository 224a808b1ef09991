#pragma once
// Waits for data on readers or for entity statuses, with a timeout, and can be woken from
// another thread (a guard condition) so a subscriber loop shuts down promptly.
#include <chrono>
#include <cstdint>
#include <vector>

#include <dds/dds.h>

#include "vg/dds/entity.hpp"
#include "vg/dds/participant.hpp"

namespace vg::dds {

class WaitSet {
 public:
  using Token = dds_attach_t;

  explicit WaitSet(const Participant& participant);

  // Ready while `reader` holds any sample (a read condition; deleted with the WaitSet).
  void attach_data(dds_entity_t reader, Token token);
  // Ready while one of `status_mask` (DDS_*_STATUS bits) is set on `entity`; sets the
  // entity's status mask to exactly those. Reading the status (e.g.
  // Reader::liveliness_changed) resets it.
  void attach_status(dds_entity_t entity, std::uint32_t status_mask, Token token);

  // Thread-safe: the current (or next) wait() returns with woken = true.
  void wake();

  struct Result {
    std::vector<Token> ready;  // tokens of the attached entities that triggered
    bool woken{false};         // wake() was called
    bool timed_out() const noexcept { return ready.empty() && !woken; }
  };
  Result wait(std::chrono::nanoseconds timeout);

 private:
  Entity waitset_;
  Entity guard_;
  std::vector<Entity> conditions_;
};

}  // namespace vg::dds
