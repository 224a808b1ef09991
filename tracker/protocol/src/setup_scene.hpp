#pragma once
// What the 4-DOF and 6-DOF protocol setups share: the thesis's camera from its horizontal FOV
// (k1 on the distorted lens), the sensor's read noise, the seed, and the lens in the label.
#include <numbers>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "vg/protocol/mouse4d_protocol.hpp"
#include "vg/synth/synthetic_camera.hpp"

namespace vg::protocol {

// Setup: any protocol setup with lens, width, height, hfov_deg, k1, read_noise_dn and seed.
// The caller adds the device.
template <class Setup>
synth::Scene setup_scene(std::string name, const Setup& setup, synth::Motion motion) {
  synth::Scene s;
  s.name = std::move(name);
  std::vector<double> dist;
  if (setup.lens == Lens::Distorted) dist = {setup.k1, 0, 0, 0, 0};
  s.camera =
      camera::from_fov(setup.width, setup.height, setup.hfov_deg * (std::numbers::pi / 180), dist);
  s.sensor.read_noise_dn = setup.read_noise_dn;
  s.motion = std::move(motion);
  s.seed = setup.seed;
  return s;
}

inline void write_lens_label(std::ostream& os, Lens lens, double k1) {
  if (lens == Lens::Ideal)
    os << "ideal lens";
  else
    os << "k1=" << k1;
}

}  // namespace vg::protocol
