#pragma once
// What a real camera adds to a scene beyond its lights and its sensor noise: defective (hot)
// pixels and the reflection of the LEDs on a desk (docs/synth.md "Camera effects").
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

}  // namespace vg::synth
