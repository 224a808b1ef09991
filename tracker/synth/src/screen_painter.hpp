#pragma once
// Internal: paints a projected screen (an area-integrated quadrilateral with checkerboard
// content) into the signal image.
#include "signal_image.hpp"
#include "vg/synth/projected_screen.hpp"

namespace vg::synth::detail {

// contrast overrides the screen's content contrast (0: plain white).
void paint_screen(SignalImage& signal, const ProjectedScreen& screen, double contrast,
                  double scale);

}  // namespace vg::synth::detail
