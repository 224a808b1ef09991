#include "vg/input/tracker_listener.hpp"

#include <chrono>
#include <iostream>
#include <optional>
#include <vector>

#include "vg/dds/participant.hpp"
#include "vg/dds/sample_subscriber.hpp"

namespace vg::input {

struct TrackerListener::Dds {
  explicit Dds(int domain)
      : participant(static_cast<dds_domainid_t>(domain)),
        subscriber(participant,
                   {dds::TopicKind::Pose6, dds::TopicKind::Pose4, dds::TopicKind::Trigger,
                    dds::TopicKind::Cursor, dds::TopicKind::Screen, dds::TopicKind::Status}) {}
  dds::Participant participant;
  dds::SampleSubscriber subscriber;
  std::uint64_t rejected_before{0};  // of earlier runs
  std::uint64_t over_limit_before{0};
};

TrackerListener::TrackerListener(InputQueue& queue) : queue_(queue) {}

TrackerListener::~TrackerListener() { stop(); }

void TrackerListener::start(int domain) {
  if (running_.load()) return;
  auto dds = std::make_unique<Dds>(domain);  // throws before anything changes
  dds->rejected_before = rejected_.load();
  dds->over_limit_before = over_limit_.load();
  dds_ = std::move(dds);
  running_ = true;
  thread_ = std::thread([this] { listen(); });
}

void TrackerListener::stop() {
  if (running_.exchange(false)) {
    dds_->subscriber.wake();
    thread_.join();
  }
  dds_.reset();
}

void TrackerListener::listen() {
  using namespace std::chrono_literals;
  std::vector<dds::SampleSubscriber::DeviceGone> gone;
  while (running_.load()) {
    dds_->subscriber.wait(20ms);
    gone.clear();
    queue_.push_read(dds_->subscriber.take_all(gone));
    // Status, trigger and screen writers leave with the same tracker; its pose or cursor
    // stream is what the scene follows.
    for (const auto& g : gone) {
      if (g.topic == dds::TopicKind::Pose6 || g.topic == dds::TopicKind::Pose4 ||
          g.topic == dds::TopicKind::Cursor) {
        queue_.mark_gone(g.device);
      }
    }
    rejected_.store(dds_->rejected_before + dds_->subscriber.rejected());
    over_limit_.store(dds_->over_limit_before + dds_->subscriber.refused_over_instance_limit());
    for (const auto& m : dds_->participant.take_qos_mismatches()) {
      const std::string text = dds::describe(m);
      std::cerr << "vg-plugin: DDS: " << text << '\n';
      std::lock_guard l(problem_m_);
      qos_problem_ = text;
    }
  }
}

std::string TrackerListener::qos_problem() const {
  std::lock_guard l(problem_m_);
  return qos_problem_;
}

}  // namespace vg::input
