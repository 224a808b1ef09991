#include "vg/input/input_queue.hpp"

#include <algorithm>
#include <array>

#include "vg/record/validate.hpp"

namespace vg::input {

const record::SampleHeader& header_of(const record::Sample& sample) {
  return std::visit([](const auto& s) -> const record::SampleHeader& { return s.header; }, sample);
}

namespace {

// The variant indices of the samples a tracker sends continuously (the keys of their slots):
// the ones whose writers are watched for going away, and that an edge takes along.
const std::array<std::size_t, 3> kStreamTopics{record::Sample(record::Pose6Sample{}).index(),
                                               record::Sample(record::Pose4Sample{}).index(),
                                               record::Sample(record::CursorSample{}).index()};

bool is_stream(const record::Sample& s) {
  return std::find(kStreamTopics.begin(), kStreamTopics.end(), s.index()) != kStreamTopics.end();
}

bool is_edge(const record::Sample& s) { return std::holds_alternative<record::TriggerSample>(s); }

// Frame order; at equal frames the streams' samples before the edges, so an edge acts at the
// pose or cursor of its own frame.
void sort_by_frame(std::vector<record::Sample>& samples) {
  std::stable_sort(samples.begin(), samples.end(),
                   [](const record::Sample& a, const record::Sample& b) {
                     const auto fa = header_of(a).frame;
                     const auto fb = header_of(b).frame;
                     if (fa != fb) return fa < fb;
                     return !is_edge(a) && is_edge(b);
                   });
}

}  // namespace

InputQueue::InputQueue(SampleFilter filter, std::size_t edge_capacity)
    : filter_(std::move(filter)), edge_capacity_(std::max<std::size_t>(edge_capacity, 1)) {}

void InputQueue::set_filter(SampleFilter filter) {
  std::lock_guard lock(mutex_);
  filter_ = std::move(filter);
}

void InputQueue::push(record::Sample sample) {
  std::lock_guard lock(mutex_);
  ++counters_.received;
  if (auto why = filter_.check(sample)) return drop_locked(sample, *why);
  accept_locked(std::move(sample));
}

void InputQueue::push_read(record::Sample sample) {
  std::lock_guard lock(mutex_);
  push_read_locked(std::move(sample));
}

void InputQueue::push_read(std::vector<record::Sample> samples) {
  sort_by_frame(samples);
  std::lock_guard lock(mutex_);
  for (auto& s : samples) push_read_locked(std::move(s));
}

void InputQueue::push_read_locked(record::Sample sample) {
  ++counters_.received;
  if (auto why = filter_.check_limits(sample)) return drop_locked(sample, *why);
  accept_locked(std::move(sample));
}

void InputQueue::drop_locked(const record::Sample& sample, const std::string& why) {
  ++counters_.dropped;
  counters_.last_drop_reason = std::string(record::topic_of(sample)) + ": " + why;
}

void InputQueue::accept_locked(record::Sample sample) {
  ++counters_.accepted;
  if (is_stream(sample)) gone_.erase(header_of(sample).device);
  if (is_edge(sample)) {
    if (edges_.size() >= edge_capacity_) {
      edges_.pop_front();
      ++counters_.edges_overflowed;
    }
    const auto& edge = header_of(sample);
    std::vector<record::Sample> entry;
    for (const std::size_t topic : kStreamTopics) {
      const auto it = latest_.find(std::make_pair(topic, edge.device));
      if (it == latest_.end() || header_of(it->second).frame > edge.frame) continue;
      entry.push_back(std::move(it->second));
      latest_.erase(it);
    }
    entry.push_back(std::move(sample));
    edges_.push_back(std::move(entry));
    return;
  }
  auto key = std::make_pair(sample.index(), header_of(sample).device);
  auto [it, inserted] = latest_.try_emplace(std::move(key), std::move(sample));
  if (!inserted) {
    ++counters_.coalesced;
    it->second = std::move(sample);
  }
}

std::vector<record::Sample> InputQueue::drain() {
  std::vector<record::Sample> out;
  {
    std::lock_guard lock(mutex_);
    out.reserve(latest_.size() + edges_.size());
    for (auto& entry : edges_) {
      for (auto& s : entry) out.push_back(std::move(s));
    }
    edges_.clear();
    for (auto& [key, sample] : latest_) out.push_back(std::move(sample));
    latest_.clear();
  }
  sort_by_frame(out);
  return out;
}

void InputQueue::mark_gone(const std::string& device) {
  std::lock_guard lock(mutex_);
  ++counters_.devices_gone;
  gone_.insert(device);
}

std::vector<std::string> InputQueue::take_gone() {
  std::lock_guard lock(mutex_);
  std::vector<std::string> out(gone_.begin(), gone_.end());
  gone_.clear();
  return out;
}

InputCounters InputQueue::counters() const {
  std::lock_guard lock(mutex_);
  return counters_;
}

}  // namespace vg::input
