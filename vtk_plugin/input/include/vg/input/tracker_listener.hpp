#pragma once
// The plugin's DDS side, without VTK: joins a domain, subscribes to every Vision Graph topic
// and, on its own thread, pushes each sample into an InputQueue and marks there the devices
// whose tracker went away. That is decided per device id, from the DDS instance of its pose
// or cursor (no live writer any more: the tracker was killed and its lease expired, or it
// closed), so one dead tracker marks only its own devices lost.
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "vg/input/input_queue.hpp"

namespace vg::input {

class TrackerListener {
 public:
  // `queue` must outlive the listener.
  explicit TrackerListener(InputQueue& queue);
  ~TrackerListener();
  TrackerListener(const TrackerListener&) = delete;
  TrackerListener& operator=(const TrackerListener&) = delete;

  // Joins DDS domain `domain` (configuration from CYCLONEDDS_URI) and starts the thread; does
  // nothing when already running. Throws std::runtime_error (dds::DdsError) when DDS cannot be
  // set up.
  void start(int domain);
  void stop();
  bool running() const noexcept { return running_.load(); }
  // Wire samples the DDS layer refused (NaN, absurd values) since the first start.
  std::uint64_t rejected() const noexcept { return rejected_.load(); }
  // Samples of new device ids DDS refused since the first start because a topic's reader
  // already held vg::dds::kMaxReaderInstances ids (a peer inventing ids).
  std::uint64_t over_device_limit() const noexcept { return over_limit_.load(); }
  // The newest incompatible QoS of a reader (a writer it cannot match: policy, topic, remote;
  // each is also printed on stderr when found); empty when none.
  std::string qos_problem() const;

 private:
  void listen();
  struct Dds;  // the participant and the subscriber
  InputQueue& queue_;
  std::unique_ptr<Dds> dds_;
  std::thread thread_;
  std::atomic<bool> running_{false};
  std::atomic<std::uint64_t> rejected_{0};
  std::atomic<std::uint64_t> over_limit_{0};
  mutable std::mutex problem_m_;
  std::string qos_problem_;
};

}  // namespace vg::input
