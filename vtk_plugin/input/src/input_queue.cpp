#include "vg/input/input_queue.hpp"

#include <algorithm>

#include "vg/record/validate.hpp"

namespace vg::input {

const record::SampleHeader& header_of(const record::Sample& sample) {
  return std::visit([](const auto& s) -> const record::SampleHeader& { return s.header; }, sample);
}

namespace {

// The samples a tracker sends continuously: the ones whose writers are watched for going away.
bool is_stream(const record::Sample& s) {
  return std::holds_alternative<record::Pose6Sample>(s) ||
         std::holds_alternative<record::Pose4Sample>(s) ||
         std::holds_alternative<record::CursorSample>(s);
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
  if (std::holds_alternative<record::TriggerSample>(sample)) {
    if (edges_.size() >= edge_capacity_) {
      edges_.pop_front();
      ++counters_.edges_overflowed;
    }
    edges_.push_back(std::move(sample));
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
    for (auto& [key, sample] : latest_) out.push_back(std::move(sample));
    latest_.clear();
    for (auto& e : edges_) out.push_back(std::move(e));
    edges_.clear();
  }
  const auto is_edge = [](const record::Sample& s) {
    return std::holds_alternative<record::TriggerSample>(s);
  };
  std::stable_sort(out.begin(), out.end(), [&](const record::Sample& a, const record::Sample& b) {
    const auto fa = header_of(a).frame;
    const auto fb = header_of(b).frame;
    if (fa != fb) return fa < fb;
    return !is_edge(a) && is_edge(b);
  });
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
