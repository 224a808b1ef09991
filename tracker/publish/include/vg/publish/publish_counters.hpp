#pragma once
// Thread-safe counters of a publishing node: how many samples went out, how many were
// refused as invalid (NaN, absurd values, a lost pose carrying a pose) and why, last.
#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>

namespace vg::publish {

class PublishCounters {
 public:
  void count_published() noexcept { published_.fetch_add(1, std::memory_order_relaxed); }
  void count_rejected(std::string why) {
    rejected_.fetch_add(1, std::memory_order_relaxed);
    std::lock_guard l(m_);
    last_rejection_ = std::move(why);
  }
  std::uint64_t published() const noexcept { return published_.load(std::memory_order_relaxed); }
  std::uint64_t rejected() const noexcept { return rejected_.load(std::memory_order_relaxed); }
  std::string last_rejection() const {
    std::lock_guard l(m_);
    return last_rejection_;
  }

 private:
  std::atomic<std::uint64_t> published_{0};
  std::atomic<std::uint64_t> rejected_{0};
  mutable std::mutex m_;
  std::string last_rejection_;
};

}  // namespace vg::publish
