#pragma once
// The laser's cursor as the desktop pointer: each visible cursor sample of the followed device
// moves the pointer to its desktop pixel (region.hpp); each trigger edge of the trigger device
// presses or releases the button there. A hidden cursor leaves the pointer where it is. A
// button held when the trigger device goes away, or when this object goes, is released.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "vg/pointer/pointer_device.hpp"
#include "vg/pointer/region.hpp"
#include "vg/record/samples.hpp"

namespace vg::pointer {

struct FollowOptions {
  std::string device;          // the cursor's device id; empty: the first one that shows up
  std::string trigger_device;  // whose trigger clicks; empty: the cursor's device
  int button{1};               // X button number (1 left, 2 middle, 3 right)
  Region region;               // where the projected screen lies on the desktop
};

struct FollowCounts {
  std::uint64_t moves{0};
  std::uint64_t presses{0}, releases{0};
  std::uint64_t hidden{0};         // cursor samples without a visible cursor
  std::uint64_t other_devices{0};  // samples of devices not followed
};

class CursorFollower {
 public:
  // `log` gets one line per event worth telling (the device followed, a button released
  // because its trigger device went away).
  CursorFollower(PointerDevice& device, FollowOptions options,
                 std::function<void(const std::string&)> log);
  ~CursorFollower();
  CursorFollower(const CursorFollower&) = delete;
  CursorFollower& operator=(const CursorFollower&) = delete;

  void handle(const record::Sample& sample);
  // The writer of `device`'s trigger is gone (its lease ran out or it left).
  void trigger_device_gone(const std::string& device);

  const FollowCounts& counts() const noexcept { return counts_; }
  std::optional<DesktopPixel> last_pixel() const noexcept { return last_; }

 private:
  void cursor(const record::CursorSample& s);
  void trigger(const record::TriggerSample& s);
  const std::string& trigger_device() const noexcept;

  PointerDevice& device_;
  FollowOptions options_;
  std::function<void(const std::string&)> log_;
  std::optional<DesktopPixel> last_;
  bool pressed_{false};
  FollowCounts counts_;
};

}  // namespace vg::pointer
