#include "vg/dds/drain.hpp"

#include <chrono>
#include <vector>

namespace vg::dds {

void drain_until(SampleSubscriber& subscriber, const std::atomic<bool>& stop, double duration_s,
                 const std::function<void(const record::Sample&)>& on_sample,
                 const std::function<void(const SampleSubscriber::DeviceGone&)>& on_gone) {
  using Clock = std::chrono::steady_clock;
  const auto end = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                      std::chrono::duration<double>(duration_s));
  std::vector<SampleSubscriber::DeviceGone> gone;
  while (!stop.load() && (duration_s == 0 || Clock::now() < end)) {
    subscriber.wait(std::chrono::milliseconds(100));
    gone.clear();
    for (const auto& sample : subscriber.take_all(gone)) on_sample(sample);
    for (const auto& g : gone) on_gone(g);
  }
}

}  // namespace vg::dds
