#include "vg/pointer/cursor_follower.hpp"

#include <type_traits>
#include <variant>

namespace vg::pointer {

CursorFollower::CursorFollower(PointerDevice& device, FollowOptions options,
                               std::function<void(const std::string&)> log)
    : device_(device), options_(std::move(options)), log_(std::move(log)) {}

CursorFollower::~CursorFollower() {
  if (pressed_) device_.button(options_.button, false);
}

const std::string& CursorFollower::trigger_device() const noexcept {
  return options_.trigger_device.empty() ? options_.device : options_.trigger_device;
}

void CursorFollower::handle(const record::Sample& sample) {
  std::visit(
      [&](const auto& s) {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, record::CursorSample>) {
          cursor(s);
        } else if constexpr (std::is_same_v<S, record::TriggerSample>) {
          trigger(s);
        }
      },
      sample);
}

void CursorFollower::cursor(const record::CursorSample& s) {
  if (options_.device.empty()) {
    options_.device = s.header.device;
    log_("following the cursor of '" + options_.device + "'");
  }
  if (s.header.device != options_.device) {
    ++counts_.other_devices;
    return;
  }
  if (!s.visible || !s.normalised) {
    ++counts_.hidden;
    return;
  }
  const DesktopPixel p = desktop_pixel(options_.region, *s.normalised);
  if (last_ && last_->x == p.x && last_->y == p.y) return;
  device_.move_to(p.x, p.y);
  last_ = p;
  ++counts_.moves;
}

void CursorFollower::trigger(const record::TriggerSample& s) {
  if (trigger_device().empty() || s.header.device != trigger_device()) {
    ++counts_.other_devices;
    return;
  }
  if (s.pressed == pressed_) return;  // an edge already applied
  device_.button(options_.button, s.pressed);
  pressed_ = s.pressed;
  ++(s.pressed ? counts_.presses : counts_.releases);
}

void CursorFollower::trigger_device_gone(const std::string& device) {
  if (!pressed_ || device != trigger_device()) return;
  device_.button(options_.button, false);
  pressed_ = false;
  ++counts_.releases;
  log_("trigger of '" + device + "' gone while pressed: button " + std::to_string(options_.button) +
       " released");
}

}  // namespace vg::pointer
