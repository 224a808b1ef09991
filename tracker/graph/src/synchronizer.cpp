#include "vg/graph/synchronizer.hpp"

namespace vg::graph {

void Synchronizer::add_participant() {
  std::lock_guard l(m_);
  ++expected_;
}

void Synchronizer::release_locked() {
  arrived_ = 0;
  ++generation_;
  cv_.notify_all();
}

bool Synchronizer::arrive_and_wait(std::stop_token st) {
  std::unique_lock l(m_);
  const std::uint64_t gen = generation_;
  if (++arrived_ >= expected_) {
    release_locked();
    l.unlock();
    timer().add_in();
    return true;
  }
  if (!cv_.wait(l, st, [&] { return generation_ != gen; })) {
    --arrived_;
    return false;
  }
  l.unlock();
  timer().add_in();
  return true;
}

void Synchronizer::drop_participant() {
  std::lock_guard l(m_);
  if (expected_ > 0) --expected_;
  if (arrived_ > 0 && arrived_ >= expected_) release_locked();
}

int Synchronizer::participants() const {
  std::lock_guard l(m_);
  return expected_;
}

std::uint64_t Synchronizer::generation() const {
  std::lock_guard l(m_);
  return generation_;
}

NodeStats Synchronizer::stats() const {
  NodeStats s = Node::stats();
  s.iterations = generation();
  return s;
}

}  // namespace vg::graph
