#include "vg/dds/sample_publisher.hpp"

#include <mutex>
#include <thread>
#include <tuple>

#include "topic_slots.hpp"
#include "vg/core/clock.hpp"
#include "vg/dds/convert.hpp"

namespace vg::dds {

// One lazily created writer per topic. The mutex lets statuses be polled from another
// thread than the publishing one.
struct SamplePublisher::Writers {
  std::mutex m;
  detail::TopicSlots<Writer> all;
};

namespace {

template <class W>
W& ensure(std::optional<W>& slot, const Participant& p) {
  if (!slot) slot.emplace(p);
  return *slot;
}

}  // namespace

SamplePublisher::SamplePublisher(const Participant& participant)
    : participant_(&participant), writers_(std::make_unique<Writers>()) {}
SamplePublisher::~SamplePublisher() = default;
SamplePublisher::SamplePublisher(SamplePublisher&&) noexcept = default;
SamplePublisher& SamplePublisher::operator=(SamplePublisher&&) noexcept = default;

void SamplePublisher::publish(const record::Sample& sample) {
  std::visit(
      [&](const auto& s) {
        using S = std::decay_t<decltype(s)>;
        using W = WireOfT<S>;
        W wire = to_wire(s);  // throws InvalidSample before anything is sent
        if (s.header.publish_ns == 0) {
          if constexpr (requires { wire.publish_ns; }) {
            wire.publish_ns = monotonic_now_ns();
          } else {
            wire.stamp_ns = monotonic_now_ns();
          }
        }
        std::lock_guard l(writers_->m);
        auto& slot = std::get<std::optional<Writer<W>>>(writers_->all);
        ensure(slot, *participant_).write(wire);
      },
      sample);
}

void SamplePublisher::prepare(TopicKind kind) {
  std::lock_guard l(writers_->m);
  detail::visit_slot(writers_->all, kind, [&](auto& slot) { ensure(slot, *participant_); });
}

MatchStatus SamplePublisher::publication_matched(TopicKind kind) const {
  std::lock_guard l(writers_->m);
  return detail::visit_slot(writers_->all, kind, [](auto& slot) {
    return slot ? slot->publication_matched() : MatchStatus{};
  });
}

bool SamplePublisher::wait_for_readers(TopicKind kind, std::uint32_t count,
                                       std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  {
    std::lock_guard l(writers_->m);
    detail::visit_slot(writers_->all, kind, [&](auto& slot) { ensure(slot, *participant_); });
  }
  // Poll without holding the lock, so publishing goes on meanwhile.
  for (;;) {
    if (publication_matched(kind).current_count >= count) return true;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

}  // namespace vg::dds
