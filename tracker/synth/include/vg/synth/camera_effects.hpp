#pragma once
// What a real camera adds to a scene beyond its lights and its sensor noise: defective (hot)
// pixels, the reflection of the LEDs on a desk, vignetting, flickering room light, blooming of
// saturated pixels (docs/synth.md "Camera effects").
namespace vg::synth {

// Hot pixels: sensor defects whose dark current shows as a bright pixel in every frame, at
// positions fixed by the scene's seed (the same sensor, the same defects). Each one adds an
// excess signal drawn once in [level_dn / 2, level_dn] (before shot noise; not scaled by the
// exposure); pair_fraction of them are two horizontally adjacent pixels (a defect couplet,
// which a two-pixel minimum area does not reject).
struct HotPixels {
  int count{0};               // 0..100000
  double level_dn{200.0};     // 0..1000 DN
  double pair_fraction{0.0};  // 0..1
};

// A glossy desk under the device: a horizontal plane y = plane_y_m in the camera frame (the
// camera's y axis points down, so the desk lies plane_y_m below the optical axis). Each LED
// above it shows a second, mirrored image: the LED's mirror image through the plane (position
// and emission axis mirrored), its level times `reflectance`, blurred by a further gaussian of
// blur_px (the surface's roughness). The desk hides nothing (an LED below the plane is drawn,
// without a reflection).
struct DeskReflection {
  double plane_y_m{0.1};    // (0, 100] m
  double reflectance{0.1};  // [0, 1]: 0.04-0.1 for a varnished or plastic desk top
  double blur_px{1.5};      // [0, 50] px
};

// Mains flicker of the room light: lamps on an AC supply brighten twice per mains cycle, so the
// ambient light is A (1 + depth cos(2 pi (2 mains_hz) t + phase)). Each row integrates it over
// its exposure (the scene's exposure_fraction of the frame period), which scales the
// modulation by sinc(pi 2 mains_hz T): an exposure of whole flicker periods (10 ms at 50 Hz)
// sees none. Rows exposed at different times (rolling shutter) see bands.
struct MainsFlicker {
  double mains_hz{50.0};  // 50 or 60 (1..1000 accepted)
  // 0..1 (0: off): incandescent ~0.1, magnetic-ballast tubes ~0.35, cheap LED lamps up to 1.
  double depth{0.0};
  double phase_deg{0.0};  // of the flicker at t = 0 (frame 0's mid-exposure)
};

// Blooming: a pixel holds at most full_well_dn of charge (in DN at unit gain); the excess
// spills into its neighbours, along its column (a CCD's or a CMOS sensor's overflow path)
// and, for the share along_rows, along its row, filling each neighbour to the full well
// before passing on; charge that reaches the image's edge is lost. 0: no blooming.
struct Blooming {
  double full_well_dn{0.0};  // 0 or 50..8192 DN
  double along_rows{0.0};    // 0..1: the share of the excess that spreads along the row
};

}  // namespace vg::synth
