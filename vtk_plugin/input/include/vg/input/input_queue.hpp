#pragma once
// The hand-over between the DDS listener thread and the render thread (as ParaView's VR
// plugin does it): the newest pose, cursor, screen and status sample per device wait in a
// latest-value slot, so a slow frame never builds a backlog; trigger edges go into a small
// bounded queue, because a press or release must not be lost. Invalid samples are dropped
// and counted here, before they can reach the scene.
#include <cstdint>
#include <deque>
#include <map>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "vg/input/sample_filter.hpp"
#include "vg/record/samples.hpp"

namespace vg::input {

struct InputCounters {
  std::uint64_t received{0};  // samples pushed (accepted or not)
  std::uint64_t accepted{0};
  std::uint64_t dropped{0};           // failed the filter
  std::uint64_t coalesced{0};         // overwritten in their slot before the render thread saw them
  std::uint64_t edges_overflowed{0};  // trigger edges lost to a full edge queue (oldest first)
  std::string last_drop_reason;
};

class InputQueue {
 public:
  explicit InputQueue(SampleFilter filter = SampleFilter{}, std::size_t edge_capacity = 64);

  // Any thread.
  void push(record::Sample sample);
  // Render thread: everything new since the last drain, ordered by frame index (at equal
  // frames, poses and cursors come before trigger edges, so an edge acts at its pose).
  std::vector<record::Sample> drain();

  InputCounters counters() const;
  void set_filter(SampleFilter filter);

 private:
  mutable std::mutex mutex_;
  SampleFilter filter_;
  std::size_t edge_capacity_;
  std::map<std::pair<std::size_t, std::string>, record::Sample> latest_;  // (topic, device)
  std::deque<record::Sample> edges_;
  InputCounters counters_;
};

// The device id and frame of any sample.
const record::SampleHeader& header_of(const record::Sample& sample);

}  // namespace vg::input
