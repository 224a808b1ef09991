#pragma once
// The trigger button: Lt lit means pressed. Turns the per-frame "lit" observations into
// press/release edges. With confirm_frames = 1 an edge comes out on the very frame that shows
// the change; with N it needs N consecutive frames that agree, so it comes out N - 1 frames
// later (default 2: one frame of delay, one-frame glitches suppressed). Frames where the
// pattern was not identified carry no evidence: they neither confirm nor break a run.
#include <cstdint>
#include <optional>

namespace vg::identify {

struct TriggerEdge {
  bool pressed{false};
  std::int64_t frame{0};             // frame on which the edge is emitted
  std::int64_t first_seen_frame{0};  // first frame that showed the new state
};

class TriggerDebouncer {
 public:
  // Throws std::invalid_argument unless 1 <= confirm_frames <= 16.
  explicit TriggerDebouncer(int confirm_frames = 2);

  // lit: the trigger LED was seen in this frame; nullopt when the pattern was not identified.
  std::optional<TriggerEdge> update(std::int64_t frame, std::optional<bool> lit);

  bool pressed() const { return pressed_; }
  int confirm_frames() const { return confirm_; }
  void reset() { pressed_ = false, run_ = 0; }

 private:
  int confirm_;
  bool pressed_{false};
  int run_{0};  // consecutive observations disagreeing with the current state
  std::int64_t run_start_{0};
};

}  // namespace vg::identify
