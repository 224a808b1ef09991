#include "vg/vtk/vgTrackerInputSource.h"

#include <atomic>
#include <chrono>
#include <mutex>
#include <optional>
#include <thread>

#include <vtkObjectFactory.h>

#include "vg/dds/participant.hpp"
#include "vg/dds/sample_subscriber.hpp"
#include "vg/input/input_queue.hpp"

vtkStandardNewMacro(vgTrackerInputSource)

struct vgTrackerInputSource::Internals {
  vg::input::InputQueue queue;
  std::optional<vg::dds::Participant> participant;
  std::optional<vg::dds::SampleSubscriber> subscriber;
  std::thread listener;
  std::atomic<bool> running{false};
  std::atomic<std::uint64_t> dds_rejected{0};
  std::atomic<std::uint64_t> liveliness_lost{0};
  std::atomic<std::uint64_t> liveliness_taken{0};

  void Listen() {
    using namespace std::chrono_literals;
    constexpr vg::dds::TopicKind kStreams[] = {vg::dds::TopicKind::Pose6, vg::dds::TopicKind::Pose4,
                                               vg::dds::TopicKind::Cursor};
    while (running.load()) {
      subscriber->wait(20ms);
      for (auto& s : subscriber->take_all()) queue.push(std::move(s));
      dds_rejected.store(subscriber->rejected());
      for (auto kind : kStreams) {
        // A writer whose lease expired (process killed) or the last writer gone (tracker
        // closed): either way the devices on that topic are no longer tracked.
        const auto l = subscriber->liveliness(kind);
        if (l.not_alive_count_change > 0 || (l.alive_count == 0 && l.alive_count_change < 0)) {
          ++liveliness_lost;
        }
      }
    }
  }
};

vgTrackerInputSource::vgTrackerInputSource() : Internal(std::make_unique<Internals>()) {}

vgTrackerInputSource::~vgTrackerInputSource() { this->Stop(); }

bool vgTrackerInputSource::Start(int domain) {
  if (this->IsRunning()) return true;
  try {
    auto& in = *this->Internal;
    in.participant.emplace(static_cast<dds_domainid_t>(domain));
    in.subscriber.emplace(
        *in.participant,
        std::initializer_list<vg::dds::TopicKind>{
            vg::dds::TopicKind::Pose6, vg::dds::TopicKind::Pose4, vg::dds::TopicKind::Trigger,
            vg::dds::TopicKind::Cursor, vg::dds::TopicKind::Screen, vg::dds::TopicKind::Status});
    in.running = true;
    in.listener = std::thread([&in] { in.Listen(); });
  } catch (const std::exception& e) {
    this->LastError = std::string("DDS subscription failed: ") + e.what();
    this->Internal->subscriber.reset();
    this->Internal->participant.reset();
    return false;
  }
  return true;
}

void vgTrackerInputSource::Stop() {
  auto& in = *this->Internal;
  if (in.running.exchange(false)) {
    in.subscriber->wake();
    in.listener.join();
  }
  in.subscriber.reset();
  in.participant.reset();
}

bool vgTrackerInputSource::IsRunning() const { return this->Internal->running.load(); }

void vgTrackerInputSource::SetLimits(const vg::input::Limits& limits) {
  this->Internal->queue.set_filter(vg::input::SampleFilter(limits));
}

void vgTrackerInputSource::Push(const vg::record::Sample& sample) {
  this->Internal->queue.push(sample);
}

std::vector<vg::record::Sample> vgTrackerInputSource::Drain() {
  return this->Internal->queue.drain();
}

std::uint64_t vgTrackerInputSource::TakeLivelinessLost() {
  const std::uint64_t total = this->Internal->liveliness_lost.load();
  const std::uint64_t fresh = total - this->Internal->liveliness_taken;
  this->Internal->liveliness_taken = total;
  return fresh;
}

vgTrackerInputStats vgTrackerInputSource::GetStats() const {
  const auto c = this->Internal->queue.counters();
  vgTrackerInputStats s;
  const std::uint64_t rejected = this->Internal->dds_rejected.load();
  s.received = c.received + rejected;
  s.accepted = c.accepted;
  s.dropped = c.dropped + rejected;
  s.coalesced = c.coalesced;
  s.edges_overflowed = c.edges_overflowed;
  s.liveliness_lost = this->Internal->liveliness_lost.load();
  s.last_drop_reason = c.last_drop_reason;
  if (rejected > 0 && s.last_drop_reason.empty()) s.last_drop_reason = "rejected by the DDS layer";
  return s;
}

std::uint64_t vgTrackerInputSource::GetSeenCount() const {
  return this->Internal->queue.counters().received + this->Internal->dds_rejected.load();
}

void vgTrackerInputSource::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  const auto s = this->GetStats();
  os << indent << "Running: " << this->IsRunning() << "\n";
  os << indent << "Received: " << s.received << " accepted: " << s.accepted
     << " dropped: " << s.dropped << " coalesced: " << s.coalesced << "\n";
}
