#pragma once
// A rigid device carrying LEDs (docs/design.md 4): the 6-DOF pattern, the 4-DOF pair, or any
// geometry. Positions in the device frame (metres); LEDs face -z (towards a camera in front).
#include <string>
#include <vector>

#include <Eigen/Core>

namespace vg::synth {

struct Led {
  std::string name;
  Eigen::Vector3d position_m{0.0, 0.0, 0.0};
  Eigen::Vector3d normal{0.0, 0.0, -1.0};  // emission axis, device frame (normalised on use)
  double radius_m{0.0015};                 // radius of the lit face (a 3 mm LED)
  // Radiance as an image level: the flat-top DN of the LED's face seen on its axis at exposure
  // scale 1. A face of fixed radiance keeps its level with distance while its image area, and
  // so its total flux, falls with the inverse square of the distance.
  double radiance_dn{230.0};
  bool on{true};
  bool marked{false};  // rendered brighter and larger (the 4-DOF device's identifiable LED)
};

struct LedDevice {
  std::string name;
  std::vector<Led> leds;
  // Emission cone: brightness falls as cos^n of the angle between the LED axis and the ray to
  // the camera (n = 4: half brightness at 33 degrees off axis).
  double emission_exponent{4.0};
  double marked_radiance_scale{1.6};
  double marked_radius_scale{1.4};
  // Name of the LED lit only while the trigger button is held (empty: none).
  std::string trigger_led;

  const Led* find(const std::string& led_name) const;
  Led* find(const std::string& led_name);
};

// The default 6-DOF pattern: L2..L5 the 80 x 60 mm rectangle, L1 identification, Lt trigger.
LedDevice mouse6d_device();
// The default 4-DOF device: A (-50, 0, 0) mm and B (+50, 0, 0) mm; mark_b marks B.
LedDevice mouse4d_device(bool mark_b = false);

}  // namespace vg::synth
