#pragma once
// One loaned take: the samples stay owned by Cyclone until this guard returns them, which it
// does on every path out of the scope (also when a visitor throws).
#include <array>
#include <cstdint>

#include <dds/dds.h>

namespace vg::dds {

class LoanGuard {
 public:
  static constexpr std::int32_t kMaxSamples = 32;

  explicit LoanGuard(dds_entity_t reader) noexcept : reader_(reader) { buffers_.fill(nullptr); }
  ~LoanGuard() {
    if (count_ > 0) (void)dds_return_loan(reader_, buffers_.data(), count_);
  }
  LoanGuard(const LoanGuard&) = delete;
  LoanGuard& operator=(const LoanGuard&) = delete;

  // dds_take / dds_take_instance with buffers_[0] == nullptr: Cyclone lends the samples.
  dds_return_t take() {
    return set(dds_take(reader_, buffers_.data(), infos_.data(), kMaxSamples, kMaxSamples));
  }
  dds_return_t take_instance(dds_instance_handle_t instance) {
    return set(dds_take_instance(reader_, buffers_.data(), infos_.data(), kMaxSamples, kMaxSamples,
                                 instance));
  }

  std::int32_t count() const noexcept { return count_; }
  const void* sample(std::int32_t i) const noexcept {
    return buffers_[static_cast<std::size_t>(i)];
  }
  const dds_sample_info_t& info(std::int32_t i) const noexcept {
    return infos_[static_cast<std::size_t>(i)];
  }

 private:
  dds_return_t set(dds_return_t n) noexcept {
    count_ = n > 0 ? n : 0;
    return n;
  }
  dds_entity_t reader_;
  std::int32_t count_{0};
  std::array<void*, kMaxSamples> buffers_{};
  std::array<dds_sample_info_t, kMaxSamples> infos_{};
};

}  // namespace vg::dds
