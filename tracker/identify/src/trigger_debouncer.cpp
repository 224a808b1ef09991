#include "vg/identify/trigger_debouncer.hpp"

#include <stdexcept>

namespace vg::identify {

TriggerDebouncer::TriggerDebouncer(int confirm_frames) : confirm_(confirm_frames) {
  if (confirm_ < 1 || confirm_ > 16)
    throw std::invalid_argument("TriggerDebouncer: confirm_frames must be in [1, 16]");
}

std::optional<TriggerEdge> TriggerDebouncer::update(std::int64_t frame, std::optional<bool> lit) {
  if (!lit) return std::nullopt;
  if (*lit == pressed_) {
    run_ = 0;
    return std::nullopt;
  }
  if (run_++ == 0) run_start_ = frame;
  if (run_ < confirm_) return std::nullopt;
  pressed_ = *lit;
  run_ = 0;
  return TriggerEdge{pressed_, frame, run_start_};
}

}  // namespace vg::identify
