#include "vg/dds/waitset.hpp"

#include <array>
#include <limits>

#include "vg/dds/error.hpp"

namespace vg::dds {
namespace {
// Reserved token of the guard condition; attach() refuses it.
constexpr WaitSet::Token kWakeToken = std::numeric_limits<WaitSet::Token>::min();
}  // namespace

WaitSet::WaitSet(const Participant& participant)
    : waitset_(check(dds_create_waitset(participant.handle()), "dds_create_waitset")),
      guard_(check(dds_create_guardcondition(participant.handle()), "dds_create_guardcondition")) {
  check(dds_waitset_attach(waitset_.get(), guard_.get(), kWakeToken), "dds_waitset_attach");
}

void WaitSet::attach_data(dds_entity_t reader, Token token) {
  if (token == kWakeToken) throw DdsError("WaitSet token reserved", DDS_RETCODE_BAD_PARAMETER);
  Entity cond(check(dds_create_readcondition(reader, DDS_ANY_STATE), "dds_create_readcondition"));
  check(dds_waitset_attach(waitset_.get(), cond.get(), token), "dds_waitset_attach");
  conditions_.push_back(std::move(cond));
}

void WaitSet::attach_status(dds_entity_t entity, std::uint32_t status_mask, Token token) {
  if (token == kWakeToken) throw DdsError("WaitSet token reserved", DDS_RETCODE_BAD_PARAMETER);
  // Only these statuses may trigger the waitset (else e.g. DATA_AVAILABLE would too).
  check(dds_set_status_mask(entity, status_mask), "dds_set_status_mask");
  check(dds_waitset_attach(waitset_.get(), entity, token), "dds_waitset_attach");
}

void WaitSet::wake() { (void)dds_set_guardcondition(guard_.get(), true); }

WaitSet::Result WaitSet::wait(std::chrono::nanoseconds timeout) {
  std::array<dds_attach_t, 16> triggered{};
  const dds_return_t n =
      check(dds_waitset_wait(waitset_.get(), triggered.data(), triggered.size(), timeout.count()),
            "dds_waitset_wait");
  Result result;
  for (dds_return_t i = 0; i < n && i < static_cast<dds_return_t>(triggered.size()); ++i) {
    const Token t = triggered[static_cast<std::size_t>(i)];
    if (t == kWakeToken) {
      bool was = false;
      (void)dds_take_guardcondition(guard_.get(), &was);
      result.woken = true;
    } else {
      result.ready.push_back(t);
    }
  }
  return result;
}

}  // namespace vg::dds
