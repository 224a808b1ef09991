#pragma once
// The hand-over between the DDS listener thread and the render thread (as ParaView's VR
// plugin does it): the newest pose, cursor, screen and status sample per device wait in a
// latest-value slot, so a slow frame never builds a backlog; trigger edges go into a small
// bounded queue, because a press or release must not be lost. An edge takes its device's
// waiting pose and cursor samples of its frame or older along with it (out of their slots), so
// a newer sample of the stream cannot replace the one the edge acts at before the render thread
// drains: a blink click acts where the cursor came back, a press grabs at its frame's pose.
// Samples that break the record
// contract or the plugin's limits (SampleFilter) are dropped and counted here, before they
// can reach the scene; what the render thread drains has passed both, and the VTK classes
// trust it. Devices whose tracker went away (DDS:
// their last writer's lease expired, or it left) wait in a set until the render thread takes
// them, unless a new pose or cursor of the device arrives first.
#include <cstdint>
#include <deque>
#include <map>
#include <mutex>
#include <set>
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
  std::uint64_t edges_overflowed{0};  // trigger edges lost to a full edge queue (oldest first,
                                      // with the samples they took along)
  std::uint64_t devices_gone{0};      // mark_gone() calls
  std::string last_drop_reason;
};

class InputQueue {
 public:
  explicit InputQueue(SampleFilter filter = SampleFilter{}, std::size_t edge_capacity = 64);

  // Any thread. A sample handed over by code: the record contract and the limits are checked.
  void push(record::Sample sample);
  // Any thread. A sample a record reader has validated (dds::SampleSubscriber, the JSONL
  // reader): only the limits are checked.
  void push_read(record::Sample sample);
  // The same for what one read of the DDS readers returned, handed over at once and in frame
  // order (the readers are taken one topic after the other, trigger edges before cursors).
  void push_read(std::vector<record::Sample> samples);
  // Render thread: everything new since the last drain, ordered by frame index (at equal
  // frames, poses and cursors come before trigger edges, so an edge acts at its pose).
  std::vector<record::Sample> drain();

  // Any thread: the tracker of `device` is gone (after the samples pushed so far).
  void mark_gone(const std::string& device);
  // Render thread, after drain(): the devices gone since the last call and not back since.
  std::vector<std::string> take_gone();

  InputCounters counters() const;
  void set_filter(SampleFilter filter);

 private:
  void push_read_locked(record::Sample sample);
  void accept_locked(record::Sample sample);
  void drop_locked(const record::Sample& sample, const std::string& why);

  mutable std::mutex mutex_;
  SampleFilter filter_;
  std::size_t edge_capacity_;
  std::map<std::pair<std::size_t, std::string>, record::Sample> latest_;  // (topic, device)
  // Each entry: the streams' samples the edge took along, then the edge (the last element).
  std::deque<std::vector<record::Sample>> edges_;
  std::set<std::string> gone_;
  InputCounters counters_;
};

// The device id and frame of any sample.
const record::SampleHeader& header_of(const record::Sample& sample);

}  // namespace vg::input
