#include "status_tap.hpp"

#include <algorithm>

#include "vg/core/clock.hpp"

namespace vg::app {
namespace {

struct MainState {
  bool has{false};
  record::TrackingState state{record::TrackingState::Lost};
  std::int64_t capture_ns{0};
  std::int64_t frame{0};
};

MainState main_state(const record::Sample& s) {
  MainState m;
  std::visit(
      [&](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        m.capture_ns = x.header.capture_ns;
        m.frame = x.header.frame;
        if constexpr (std::is_same_v<T, record::Pose6Sample> ||
                      std::is_same_v<T, record::Pose4Sample>) {
          m.has = true;
          m.state = x.state;
        } else if constexpr (std::is_same_v<T, record::CursorSample>) {
          m.has = true;
          m.state = x.visible ? record::TrackingState::Tracking : record::TrackingState::Lost;
        }
      },
      s);
  return m;
}

}  // namespace

void StatusTap::write(const publish::SampleBatch& batch) {
  const Nanos now = monotonic_now_ns();
  std::lock_guard l(m_);
  ++s_.batches;
  s_.samples += batch.size();
  for (const auto& sample : batch) {
    const MainState m = main_state(sample);
    if (!m.has) continue;
    const double us = static_cast<double>(now - m.capture_ns) / 1000.0;
    latency_sum_us_ += us;
    ++latency_n_;
    s_.latency_max_us = std::max(s_.latency_max_us, us);
    latency_run_sum_us_ += us;
    ++s_.latency_run_n;
    s_.latency_run_max_us = std::max(s_.latency_run_max_us, us);
    s_.state = m.state;
    s_.last_frame = m.frame;
    if (m.state == record::TrackingState::Tracking)
      ++s_.tracking;
    else
      ++s_.lost;
  }
}

TapSnapshot StatusTap::snapshot() {
  std::lock_guard l(m_);
  TapSnapshot out = s_;
  out.latency_mean_us = latency_n_ ? latency_sum_us_ / static_cast<double>(latency_n_) : 0;
  out.latency_run_mean_us =
      s_.latency_run_n ? latency_run_sum_us_ / static_cast<double>(s_.latency_run_n) : 0;
  latency_sum_us_ = 0;
  latency_n_ = 0;
  s_.latency_max_us = 0;
  return out;
}

}  // namespace vg::app
