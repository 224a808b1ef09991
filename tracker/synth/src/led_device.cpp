#include "vg/synth/led_device.hpp"

#include <algorithm>
#include <utility>

namespace vg::synth {

const Led* LedDevice::find(const std::string& led_name) const {
  const auto it =
      std::find_if(leds.begin(), leds.end(), [&](const Led& l) { return l.name == led_name; });
  return it == leds.end() ? nullptr : &*it;
}

Led* LedDevice::find(const std::string& led_name) {
  return const_cast<Led*>(std::as_const(*this).find(led_name));
}

LedDevice mouse6d_device() {
  LedDevice d;
  d.name = "mouse6d";
  auto add = [&](const char* name, double x_mm, double y_mm) {
    Led led;
    led.name = name;
    led.position_m = {x_mm * 1e-3, y_mm * 1e-3, 0.0};
    d.leds.push_back(led);
  };
  add("L1", -25, -18);
  add("L2", -40, -30);
  add("L3", 40, -30);
  add("L4", 40, 30);
  add("L5", -40, 30);
  add("Lt", 18, 0);
  d.trigger_led = "Lt";
  return d;
}

LedDevice mouse4d_device(bool mark_b) {
  LedDevice d;
  d.name = "mouse4d";
  Led a;
  a.name = "A";
  a.position_m = {-0.05, 0.0, 0.0};
  Led b = a;
  b.name = "B";
  b.position_m = {0.05, 0.0, 0.0};
  b.marked = mark_b;
  d.leds = {a, b};
  return d;
}

}  // namespace vg::synth
