#include "vg/dds/sample_subscriber.hpp"

#include <atomic>
#include <memory>
#include <optional>
#include <tuple>

#include "topic_slots.hpp"
#include "vg/dds/convert.hpp"
#include "vg/dds/reader.hpp"
#include "vg/dds/waitset.hpp"

namespace vg::dds {

struct SampleSubscriber::Readers {
  Readers(const Participant& p) : waitset(p) {}
  detail::TopicSlots<Reader> all;
  WaitSet waitset;
  std::atomic<std::uint64_t> rejected{0};
};

SampleSubscriber::SampleSubscriber(const Participant& participant,
                                   std::initializer_list<TopicKind> kinds,
                                   const ReaderEvents& events)
    : readers_(std::make_unique<Readers>(participant)) {
  for (TopicKind kind : kinds) subscribe(participant, kind, events);
}

SampleSubscriber::SampleSubscriber(const Participant& participant,
                                   const std::vector<TopicKind>& kinds, const ReaderEvents& events)
    : readers_(std::make_unique<Readers>(participant)) {
  for (TopicKind kind : kinds) subscribe(participant, kind, events);
}

void SampleSubscriber::subscribe(const Participant& participant, TopicKind kind,
                                 const ReaderEvents& events) {
  detail::visit_slot(readers_->all, kind, [&](auto& slot) {
    if (slot) return;
    slot.emplace(participant, std::nullopt, events);
    readers_->waitset.attach_data(slot->handle(), static_cast<WaitSet::Token>(kind));
  });
}

SampleSubscriber::~SampleSubscriber() = default;
SampleSubscriber::SampleSubscriber(SampleSubscriber&&) noexcept = default;
SampleSubscriber& SampleSubscriber::operator=(SampleSubscriber&&) noexcept = default;

std::vector<record::Sample> SampleSubscriber::take_all() {
  std::vector<DeviceGone> ignored;
  return take_all(ignored);
}

std::vector<record::Sample> SampleSubscriber::take_all(std::vector<DeviceGone>& gone) {
  std::vector<record::Sample> edges;
  std::vector<record::Sample> out;
  std::vector<std::string> gone_here;
  const auto drain = [&](auto& s, std::vector<record::Sample>& into) {
    if (!s) return;
    gone_here.clear();
    for (const auto& wire : s->take_all(gone_here)) {
      try {
        into.emplace_back(from_wire(wire));
      } catch (const record::InvalidSample&) {
        readers_->rejected.fetch_add(1, std::memory_order_relaxed);
      }
    }
    for (auto& device : gone_here) gone.push_back({s->kind, std::move(device)});
  };
  // The trigger reader first: an edge taken now had its frame's pose or cursor, which its
  // tracker writes before it, already received, so the readers read after it hold that sample.
  detail::visit_slot(readers_->all, TopicKind::Trigger, [&](auto& s) { drain(s, edges); });
  std::apply(
      [&](auto&... slot) {
        ((slot && slot->kind == TopicKind::Trigger ? void() : drain(slot, out)), ...);
      },
      readers_->all);
  for (auto& e : edges) out.push_back(std::move(e));
  return out;
}

bool SampleSubscriber::wait(std::chrono::nanoseconds timeout) {
  return !readers_->waitset.wait(timeout).ready.empty();
}

void SampleSubscriber::wake() { readers_->waitset.wake(); }

void SampleSubscriber::on_data_available(std::function<void()> callback) {
  auto shared = std::make_shared<std::function<void()>>(std::move(callback));
  std::apply(
      [&](auto&... slot) {
        ((slot ? slot->on_data_available([shared] { (*shared)(); }) : void()), ...);
      },
      readers_->all);
}

std::uint64_t SampleSubscriber::rejected() const noexcept {
  return readers_->rejected.load(std::memory_order_relaxed);
}

std::uint64_t SampleSubscriber::refused_over_instance_limit() const {
  std::uint64_t total = 0;
  std::apply(
      [&](const auto&... slot) {
        ((total += slot ? slot->sample_rejected().total_count : 0), ...);
      },
      readers_->all);
  return total;
}

LivelinessChanged SampleSubscriber::liveliness(TopicKind kind) const {
  LivelinessChanged out;
  detail::visit_slot(readers_->all, kind, [&](auto& slot) {
    if (slot) out = slot->liveliness_changed();
  });
  return out;
}

}  // namespace vg::dds
