#pragma once
// The synthetic camera: a scene (camera, sensor, an LED device on a scripted motion, a projected
// screen, distractor lights) rendered frame by frame into 8-bit images with their ground truth.
// Deterministic: frame k of a scene with seed s always has the same bytes, whatever order the
// frames are rendered in.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "vg/camera/camera_model.hpp"
#include "vg/synth/camera_effects.hpp"
#include "vg/synth/frame_truth.hpp"
#include "vg/synth/led_device.hpp"
#include "vg/synth/motion.hpp"
#include "vg/synth/projected_screen.hpp"
#include "vg/synth/sensor_model.hpp"
#include "vg/synth/spot.hpp"

namespace vg::synth {

namespace detail {
class SignalImage;
}

struct Scene {
  std::string name{"custom"};
  camera::CameraModel camera{camera::from_fov(640, 480, 37.0 * 3.14159265358979323846 / 180.0)};
  SensorModel sensor;
  std::optional<LedDevice> device;
  Motion motion;
  std::optional<ProjectedScreen> screen;
  // Laser spot path in screen coordinates per frame (used when screen is set); none = off.
  std::function<std::optional<cv::Point2d>(std::int64_t frame)> laser_path;
  // The first screen_white_frames frames show the screen plain white and the laser off (the
  // viewer's calibration image, docs/design.md 4).
  std::int64_t screen_white_frames{0};
  std::vector<Spot> distractors;  // extra lights, image coordinates
  // Extra lights fixed to the device, in its frame (a status LED on its case, a ring on the
  // hand that holds it catching a lamp): drawn as LEDs are, never identified as one; their
  // image positions are the truth's distractors.
  std::vector<Led> device_lights;
  // LED halo: fraction of each LED's flux in a wide gaussian around it (glare), its sigma (0:
  // 1.5 x the LED's image radius + 1 px) and its grain (Spot::halo_grain; 0: smooth). Each
  // LED's grain is fixed by the scene's seed and the LED's place on the device.
  double led_halo_fraction{0.02};
  double led_halo_sigma_px{0.0};
  double led_halo_grain{0.0};
  HotPixels hot_pixels;
  std::optional<DeskReflection> desk;
  // Rolling shutter: the rows are exposed one after the other, the last one `readout` frame
  // periods after the first (0: a global shutter; 0..1), the middle row at the frame's time
  // (the truth's). A device that moves is drawn row by row at each row's time, so it skews.
  double rolling_shutter_readout{0.0};
  // Defocus: the radius (px) of the blur circle of a point the lens is not focused on, for
  // every light (LEDs, reflections, distractors, the laser); 0: in focus.
  double defocus_radius_px{0.0};
  // Vignetting: the light reaching the image corners relative to the centre (1: none).
  double vignetting_corner{1.0};
  MainsFlicker flicker;  // of the ambient light
  Blooming blooming;
  double fps{60.0};
  // Motion blur: the exposure lasts exposure_fraction of the frame period and is integrated
  // over motion_blur_samples sub-frame poses (1: no motion blur).
  double exposure_fraction{0.5};
  int motion_blur_samples{1};
  std::uint64_t seed{1};
  std::int64_t start_stamp_ns{1'000'000'000};  // capture stamp of frame 0

  // Frames in the scene (the motion's count; < 0: endless).
  std::int64_t frame_count() const { return motion.frame_count(); }
};

struct SyntheticFrame {
  cv::Mat image;  // CV_8UC1, camera.width() x camera.height()
  FrameTruth truth;
};

class SyntheticCamera {
 public:
  // Validates the scene; throws std::invalid_argument with a clear message when it is bad.
  explicit SyntheticCamera(Scene scene);

  SyntheticFrame render(std::int64_t frame) const;
  // Ground truth only (no image), e.g. for an accuracy evaluation after the fact.
  FrameTruth truth(std::int64_t frame) const;
  // Frame `frame` (its noise, flicker, laser and stamp) with the device where the motion has it
  // at `time` (frames, fractional): a camera whose script runs on a clock of its own
  // (clock_frame_time). render(k) and truth(k) are these with time = k.
  SyntheticFrame render(std::int64_t frame, double time) const;
  FrameTruth truth(std::int64_t frame, double time) const;

  const Scene& scene() const { return scene_; }

  struct HotPixel {
    int x{0}, y{0};
    float excess_dn{0};
  };
  // The sensor's hot pixels (fixed by the scene's seed), in raster order.
  const std::vector<HotPixel>& hot_pixels() const { return hot_; }

 private:
  // The device's LEDs (those lit), its extra lights and their desk reflections at the
  // (sub-frame) time t (frames; each row at its own time with a rolling shutter), each scaled
  // by weight.
  void add_device(detail::SignalImage& signal, double t, double weight) const;
  struct DrawnSpot {
    Spot spot;
    double psf_sigma_px{0};
  };
  // Light k's spots (the device's LEDs, then its extra lights) at m: itself and its desk
  // reflection; returns how many (0: not drawn).
  int light_spots(std::size_t k, const MotionSample& m, DrawnSpot (&out)[2]) const;

  Scene scene_;
  std::vector<HotPixel> hot_;
  cv::Mat vignetting_;  // relative illumination per pixel; empty: none
};

// Named scenes, the ones `synthetic:NAME` serves: mouse6d-static, mouse6d-grid,
// mouse6d-lissajous, mouse4d-static, mouse4d-grid, laser, laser-calibration.
std::vector<std::string> scene_names();
// Throws std::invalid_argument listing the known names when `name` is unknown.
Scene make_scene(const std::string& name);
// The laser scenes' screen: 1.0 x 0.75 m, its centre distance_m in front of the camera, turned
// off_axis_deg about its vertical axis (the angle between the camera's axis and the screen's
// normal; the thesis's camera and projector axes are 15 degrees apart at 2 m, docs/design.md
// 7), seen through the camera's lens (screen_from_rectangle). Throws std::invalid_argument
// when a corner is behind the camera.
ProjectedScreen laser_screen(const camera::CameraModel& camera, double off_axis_deg = 15.0,
                             double distance_m = 2.0);
// The same scene seen by another camera (the laser screen is placed for that camera).
Scene make_scene(const std::string& name, const camera::CameraModel& camera);

}  // namespace vg::synth
