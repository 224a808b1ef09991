#pragma once
// Waking a std::condition_variable wait when a std::stop_token is stopped.
// std::condition_variable_any's stop_token overload registers a stop callback and takes a
// second internal mutex on every wait; a consumer waits with the same token item after item,
// so StopWatch registers the callback once per token and waits use the plain (futex-based)
// std::condition_variable. The callback takes the buffer's mutex before notifying, so a waiter
// that has checked stop_requested() under that mutex cannot miss the wake-up.
#include <condition_variable>
#include <mutex>
#include <optional>
#include <stop_token>

namespace vg::graph::detail {

struct WakeOnStop {
  std::mutex* m;
  std::condition_variable* cv;
  void operator()() const noexcept {
    std::lock_guard l(*m);
    cv->notify_all();
  }
};

// Must be called without holding m: the callback runs at once if st is already stopped.
class StopWatch {
 public:
  void watch(const std::stop_token& st, std::mutex& m, std::condition_variable& cv) {
    if (!st.stop_possible()) {
      cb_.reset();
      return;
    }
    if (cb_ && token_ == st && cv_ == &cv) return;
    cb_.reset();
    token_ = st;
    cv_ = &cv;
    cb_.emplace(st, WakeOnStop{&m, &cv});
  }

 private:
  std::stop_token token_;
  const std::condition_variable* cv_{nullptr};
  std::optional<std::stop_callback<WakeOnStop>> cb_;
};

// Waits on cv until pred() holds or st is stopped; returns pred(). The caller has registered
// a stop wake-up for st on this cv (StopWatch) and holds l.
template <class Pred>
bool wait_or_stop(std::condition_variable& cv, std::unique_lock<std::mutex>& l,
                  const std::stop_token& st, Pred pred) {
  while (!pred()) {
    if (st.stop_requested()) return false;
    cv.wait(l);
  }
  return true;
}

}  // namespace vg::graph::detail
