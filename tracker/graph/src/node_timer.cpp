#include "vg/graph/node_timer.hpp"

#include <algorithm>

namespace vg::graph {

namespace {
constexpr double kRateSmoothing = 0.1;  // weight of the newest interval in recent_rate_hz
}

void NodeTimer::record_iteration(Nanos busy_ns, Nanos end_ns) {
  busy_ns = std::max<Nanos>(busy_ns, 0);
  std::lock_guard l(m_);
  if (iterations_ == 0) {
    min_ = max_ = busy_ns;
    first_end_ = end_ns;
  } else {
    min_ = std::min(min_, busy_ns);
    max_ = std::max(max_, busy_ns);
    const double interval = static_cast<double>(end_ns - last_end_);
    ema_interval_ns_ = iterations_ == 1
                           ? interval
                           : (1.0 - kRateSmoothing) * ema_interval_ns_ + kRateSmoothing * interval;
  }
  last_ = busy_ns;
  sum_ += static_cast<double>(busy_ns);
  last_end_ = end_ns;
  ++iterations_;
}

NodeStats NodeTimer::snapshot() const {
  NodeStats s;
  s.items_in = in_.load(std::memory_order_relaxed);
  s.items_out = out_.load(std::memory_order_relaxed);
  s.dropped = dropped_.load(std::memory_order_relaxed);
  std::lock_guard l(m_);
  s.iterations = iterations_;
  s.proc_last_ns = last_;
  s.proc_min_ns = min_;
  s.proc_max_ns = max_;
  s.proc_mean_ns = iterations_ ? sum_ / static_cast<double>(iterations_) : 0.0;
  if (iterations_ > 1 && last_end_ > first_end_)
    s.rate_hz =
        static_cast<double>(iterations_ - 1) * 1e9 / static_cast<double>(last_end_ - first_end_);
  if (ema_interval_ns_ > 0.0) s.recent_rate_hz = 1e9 / ema_interval_ns_;
  return s;
}

}  // namespace vg::graph
