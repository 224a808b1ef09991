#pragma once
// Subscribes to a set of Vision Graph topics and hands back vg::record samples. Wire samples
// that fail validation (NaN, absurd values) are dropped and counted, never passed on.
#include <chrono>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <memory>
#include <string>
#include <vector>

#include "vg/dds/participant.hpp"
#include "vg/dds/qos.hpp"
#include "vg/dds/reader_events.hpp"
#include "vg/dds/status.hpp"
#include "vg/record/samples.hpp"

namespace vg::dds {

class SampleSubscriber {
 public:
  SampleSubscriber(const Participant& participant, std::initializer_list<TopicKind> kinds,
                   const ReaderEvents& events = {});
  SampleSubscriber(const Participant& participant, const std::vector<TopicKind>& kinds,
                   const ReaderEvents& events = {});
  ~SampleSubscriber();
  SampleSubscriber(SampleSubscriber&&) noexcept;
  SampleSubscriber& operator=(SampleSubscriber&&) noexcept;

  // Everything received since the last call, topic by topic, the trigger edges last. The
  // trigger reader is read first (so an edge's cursor or pose, which its tracker writes before
  // it, is in the same call) and its edges listed after the other topics' samples, so a
  // consumer that applies them in order presses at the cursor or pose of the edge's frame.
  std::vector<record::Sample> take_all();

  // A device whose instance on one topic has no live writer any more.
  struct DeviceGone {
    TopicKind topic;
    std::string device;
  };
  // take_all(), and in `gone` the devices whose last writer on a subscribed topic went away
  // since the last call: its lease expired (the tracker was killed) or it left (the tracker
  // closed). Per device: the other devices on the topic are not affected. A device comes
  // back with its next sample.
  std::vector<record::Sample> take_all(std::vector<DeviceGone>& gone);
  // Blocks until some topic holds data, wake() is called, or the timeout passes.
  // Returns true when data is there.
  bool wait(std::chrono::nanoseconds timeout);
  // Thread-safe: makes wait() return now.
  void wake();
  // Calls `callback` on Cyclone's receive thread whenever a subscribed topic has data (a
  // DATA_AVAILABLE listener on every reader, UntypedReader::on_data_available): taking there
  // hands a sample over without waking a waiting thread. It may call take_all() (serialise
  // concurrent calls: Cyclone may run it on more than one receive thread); it must not throw or
  // block. Set it once, before data is expected; it stays until the subscriber is destroyed.
  void on_data_available(std::function<void()> callback);

  // Wire samples dropped because they failed validation.
  std::uint64_t rejected() const noexcept;
  // Samples DDS refused because a reader already held kMaxReaderInstances device ids (polled,
  // all topics together).
  std::uint64_t refused_over_instance_limit() const;
  // Liveliness of the writers of one subscribed topic (polled; resets the change counts).
  LivelinessChanged liveliness(TopicKind kind) const;

 private:
  void subscribe(const Participant& participant, TopicKind kind, const ReaderEvents& events);
  struct Readers;
  std::unique_ptr<Readers> readers_;
};

}  // namespace vg::dds
