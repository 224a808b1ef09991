// vg-synth: renders a synthetic camera scene to an image sequence with its ground truth.
// Exit codes: 0 written, 2 bad command line or scene, or --out holding an earlier run (without
// --overwrite), 5 output not writable.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "vg/cli/parse.hpp"

#include "rig_output.hpp"
#include "synth_options.hpp"
#include "synth_output.hpp"
#include "vg/cli/output_paths.hpp"

namespace {

constexpr const char* kExamples = R"(
Output: DIR/00000.png, DIR/00001.png, ... (8-bit grey), DIR/truth.jsonl (one JSON line per
frame: true pose, LED image positions, cursor; see docs/synth.md) and DIR/camera.yaml (the camera
the images were rendered with, in the format vg-tracker --camera reads).

Scenes: mouse6d-static mouse6d-grid mouse6d-lissajous mouse4d-static mouse4d-grid laser
        laser-calibration laser-clicks

Examples:
  vg-synth --scene mouse6d-grid --out /tmp/grid6
  vg-synth --device mouse4d --motion grid --depths 0.5,1,1.5 --frames-per-point 10 --out /tmp/g4
  vg-synth --device mouse6d --pose 0,0,0.3,10,-15,5 --frames 200 --read-noise 2 --out /tmp/jit
  vg-synth --scene mouse6d-lissajous --speed 2 --blur 8 --exposure-fraction 1 --out /tmp/fast
  vg-synth --scene laser --ambient 40 --distractor 100,80,6,250 --out /tmp/laser
  vg-synth --scene mouse6d-static --fov 50 --size 800x600 --k1 -0.2 --k2 0.05 --out /tmp/wide
  vg-synth --scene mouse6d-lissajous --halo-fraction 0.3 --halo-grain 1 --hot-pixels 300 \
           --hot-pixel-pairs 0.5 --desk-y 0.06 --device-light 95,0,0 --out /tmp/harsh
  vg-synth --scene mouse6d-lissajous --analog-gain 4 --rolling-shutter 0.8 --defocus 2 \
           --vignetting 0.5 --flicker 0.3 --full-well 400 --blur 8 --out /tmp/webcam
  vg-synth --scene mouse6d-lissajous --rig 3 --frames 300 --out /tmp/rig3

--rig N (2..4): N cameras around the device's path, each its own lens, written to DIR/cam0 ..
DIR/camN-1 (each a source folder as above, truth in that camera's frame), DIR/rig.yaml (the
cameras' poses in the world: a rig file) and DIR/world-truth.jsonl (the device in the world).
)";

using vg::synth::app::open_outputs;
using vg::synth::app::synth_owns;
using vg::synth::app::SynthOptions;
using vg::synth::app::write_frames;

void add_scene_options(CLI::App& app, SynthOptions& o, std::string& out_dir) {
  app.add_option("--out", out_dir, "Output folder (created if missing)")->required();
  app.add_option("--scene", o.scene, "Named scene to start from")
      ->capture_default_str()
      ->check(CLI::IsMember(vg::synth::scene_names()));
  app.add_option("--device", o.device, "mouse6d | mouse4d | laser (picks that device's scene)")
      ->check(CLI::IsMember({"mouse6d", "mouse4d", "laser"}));
  app.add_option("--motion", o.motion, "static | grid | lissajous")
      ->check(CLI::IsMember({"static", "grid", "lissajous"}));
  app.add_option("--frames", o.frames, "Number of frames (default: the scene's)")
      ->check(CLI::Range(std::int64_t{0}, std::int64_t{10'000'000}));
  app.add_option("--seed", o.seed, "Noise seed (same seed, same bytes)")->capture_default_str();
}

void add_camera_options(CLI::App& app, SynthOptions& o) {
  auto* cam = app.add_option_group("Camera");
  cam->add_option("--fov", o.fov_deg, "Horizontal field of view, degrees (default 37)");
  cam->add_option("--size", o.size, "Image size WxH (default 640x480)");
  cam->add_option("--camera-matrix", o.camera_matrix, "fx,fy,cx,cy instead of --fov")
      ->delimiter(',');
  cam->add_option("--k1", o.k1, "Radial distortion k1");
  cam->add_option("--k2", o.k2, "Radial distortion k2");
  cam->add_option("--p1", o.p1, "Tangential distortion p1");
  cam->add_option("--p2", o.p2, "Tangential distortion p2");
  cam->add_option("--k3", o.k3, "Radial distortion k3");
}

void add_motion_options(CLI::App& app, SynthOptions& o) {
  auto* mot = app.add_option_group("Motion");
  mot->add_option("--pose", o.pose, "x,y,z,rx,ry,rz (m, deg): static pose or trajectory centre")
      ->delimiter(',');
  mot->add_option("--depths", o.depths, "Grid depths, m (e.g. 0.3,0.4,0.5)")->delimiter(',');
  mot->add_option("--grid-extent", o.grid_extent, "Grid half extents X,Y, m")->delimiter(',');
  mot->add_option("--grid-angles", o.grid_angles, "Grid orientation rx,ry,rz, deg")->delimiter(',');
  mot->add_option("--grid-points", o.grid_points, "Grid points per side")
      ->check(CLI::Range(1, 101))
      ->capture_default_str();
  mot->add_option("--frames-per-point", o.frames_per_point, "Frames held at each grid point")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  mot->add_option("--speed", o.speed, "Lissajous speed scale (1: 10 s period at 60 fps)")
      ->capture_default_str();
  mot->add_option("--peak-speed", o.peak_speed_mps, "Lissajous peak speed, m/s (overrides --speed)")
      ->check(CLI::PositiveNumber);
  mot->add_option("--trigger-period", o.trigger_period, "Trigger cycle, frames (0: never)")
      ->check(CLI::NonNegativeNumber);
  mot->add_option("--trigger-on", o.trigger_on, "Frames pressed per trigger cycle")
      ->check(CLI::NonNegativeNumber);
}

void add_device_options(CLI::App& app, SynthOptions& o) {
  auto* dev = app.add_option_group("Device");
  dev->add_option("--device-file", o.device_file,
                  "6-DOF LED geometry file (YAML/JSON, as vg-tracker)")
      ->check(CLI::ExistingFile);
  dev->add_flag("--mark-b", o.mark_b, "4-DOF: mark LED B (brighter, larger)");
  dev->add_option("--led-radiance", o.led_radiance, "LED face level on axis, DN (default 230)")
      ->check(CLI::NonNegativeNumber);
  dev->add_option("--led-radius-mm", o.led_radius_mm, "LED face radius, mm (default 1.5)")
      ->check(CLI::PositiveNumber);
  dev->add_option("--emission-exponent", o.emission_exponent, "cos^n emission cone (default 4)")
      ->check(CLI::NonNegativeNumber);
}

void add_sensor_options(CLI::App& app, SynthOptions& o) {
  auto* sen = app.add_option_group("Sensor");
  sen->add_flag("--no-noise", o.no_noise, "Noise-free render (rounding and saturation only)");
  sen->add_option("--read-noise", o.read_noise, "Read noise sigma, DN (default 1)")
      ->check(CLI::NonNegativeNumber);
  sen->add_option("--gain", o.gain, "Electrons per DN for shot noise, 0 = off (default 4)")
      ->check(CLI::NonNegativeNumber);
  sen->add_option("--ambient", o.ambient, "Ambient light level, DN (default 6)")
      ->check(CLI::NonNegativeNumber);
  sen->add_option("--ambient-gradient", o.ambient_gradient, "du,dv ambient slope, DN per px")
      ->delimiter(',');
  sen->add_option("--black-level", o.black_level, "Sensor offset, DN (default 0)")
      ->check(CLI::NonNegativeNumber);
  sen->add_option("--exposure", o.exposure, "Exposure scale on all light (default 1)")
      ->check(CLI::NonNegativeNumber);
  sen->add_option("--psf", o.psf, "Lens blur sigma, px (default 0.6)")
      ->check(CLI::Range(0.05, 50.0));
  sen->add_option("--distractor", o.distractors, "Extra light u,v,diameter_px,level_dn (repeat)");
  sen->add_option("--device-light", o.device_lights,
                  "Extra light fixed to the device x,y,z (mm, device frame; repeat)");
  sen->add_option("--blur", o.blur_samples, "Motion blur sub-frames (1: none)")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  sen->add_option("--exposure-fraction", o.exposure_fraction, "Exposure / frame period (0.5)")
      ->check(CLI::Range(0.0, 1.0));
  sen->add_option("--fps", o.fps, "Frame rate (stamps, motion blur), default 60")
      ->check(CLI::PositiveNumber);
}

// Gain, shutter, lens and light: the effects of docs/synth.md's second table.
void add_optic_options(CLI::Option_group& fx, SynthOptions& o) {
  fx.add_option("--analog-gain", o.analog_gain,
                "Analog gain, 0.1..64: signal and noise x G, saturates at 255/G (default 1)")
      ->check(CLI::Range(0.1, 64.0));
  fx.add_option("--rolling-shutter", o.rolling_shutter,
                "Rolling shutter readout: first to last row, frame periods, 0..1 (default 0)")
      ->check(CLI::Range(0.0, 1.0));
  fx.add_option("--defocus", o.defocus, "Defocus blur circle radius, px, 0..50 (default 0)")
      ->check(CLI::Range(0.0, 50.0));
  fx.add_option("--vignetting", o.vignetting,
                "Light at the image corners relative to the centre, 0.05..1 (default 1)")
      ->check(CLI::Range(0.05, 1.0));
  fx.add_option("--flicker", o.flicker, "Mains flicker depth of the ambient light, 0..1")
      ->check(CLI::Range(0.0, 1.0));
  fx.add_option("--mains-hz", o.mains_hz, "Mains frequency, Hz (light at twice it; default 50)")
      ->check(CLI::Range(1.0, 1000.0));
  fx.add_option("--flicker-phase", o.flicker_phase, "Flicker phase at frame 0, degrees")
      ->check(CLI::Range(-360.0, 360.0));
  fx.add_option("--full-well", o.full_well,
                "Blooming: charge a pixel holds, DN at gain 1, 50..8192 (default: none)")
      ->check(CLI::Range(50.0, 8192.0));
  fx.add_option("--bloom-rows", o.bloom_rows,
                "Blooming: share of the excess spilling along the row, 0..1 (default 0)")
      ->check(CLI::Range(0.0, 1.0));
}

void add_effect_options(CLI::App& app, SynthOptions& o) {
  auto* fx = app.add_option_group("Camera effects");
  fx->add_option("--halo-fraction", o.halo_fraction,
                 "Share of each LED's flux scattered into its halo, 0..1 (default 0.02)")
      ->check(CLI::Range(0.0, 1.0));
  fx->add_option("--halo-sigma", o.halo_sigma,
                 "Halo gaussian sigma, px, 0..200 (default 0: 1.5 x LED radius + 1)")
      ->check(CLI::Range(0.0, 200.0));
  fx->add_option("--halo-grain", o.halo_grain,
                 "Halo speckle: relative rms of its pixel-scale structure, 0..4 (default 0)")
      ->check(CLI::Range(0.0, 4.0));
  fx->add_option("--hot-pixels", o.hot_pixels, "Hot pixels on the sensor, fixed per seed")
      ->check(CLI::Range(0, 100000));
  fx->add_option("--hot-pixel-level", o.hot_pixel_level,
                 "Brightest hot pixel's excess, DN; each in [level/2, level] (default 200)")
      ->check(CLI::Range(0.0, 1000.0));
  fx->add_option("--hot-pixel-pairs", o.hot_pixel_pairs,
                 "Fraction of hot pixels that are two adjacent pixels, 0..1 (default 0)")
      ->check(CLI::Range(0.0, 1.0));
  fx->add_option("--desk-y", o.desk_y,
                 "Glossy desk plane y = M in the camera frame (M metres below the axis): "
                 "mirrored LED reflections")
      ->check(CLI::Range(1e-9, 100.0));
  fx->add_option("--desk-reflectance", o.desk_reflectance, "Desk reflectance, 0..1 (default 0.1)")
      ->check(CLI::Range(0.0, 1.0));
  fx->add_option("--desk-blur", o.desk_blur, "Reflection blur sigma, px, 0..50 (default 1.5)")
      ->check(CLI::Range(0.0, 50.0));
  add_optic_options(*fx, o);
}

void add_rig_options(CLI::App& app, vg::synth::RigSpec& rig, std::vector<std::string>& hide) {
  auto* r = app.add_option_group("Several cameras");
  r->add_option("--rig", rig.cameras, "Cameras around the device's path, 2..4 (0: one camera)")
      ->check(CLI::Range(0, 4));
  r->add_option("--rig-distance", rig.distance_m, "Each camera to the path's centre, m")
      ->capture_default_str();
  r->add_option("--rig-spread", rig.spread_deg,
                "Yaw between the outermost cameras, deg (default 60, 60, 75 for 2, 3, 4)");
  r->add_option("--rig-elevation", rig.elevation_deg,
                "Cameras alternately this far above and below the centre, deg")
      ->capture_default_str();
  r->add_option("--rig-hide", hide,
                "CAMERA:FIRST-LAST: that camera does not see the device in those frames "
                "(repeatable)");
}

void add_screen_options(CLI::App& app, SynthOptions& o) {
  auto* scr = app.add_option_group("Laser screen");
  scr->add_option("--screen-contrast", o.screen_contrast, "Checkerboard content contrast 0..1")
      ->check(CLI::Range(0.0, 1.0));
  scr->add_option("--screen-angle", o.screen_angle_deg,
                  "Angle between the camera's axis and the screen's normal, degrees (the screen "
                  "turned about its vertical axis; default 15)");
  scr->add_option("--screen-distance", o.screen_distance_m,
                  "Camera to screen centre, metres (default 2)");
  scr->add_flag("--laser-off", o.laser_off, "No laser spot");
}

// Before anything is written: --out holding an earlier run needs --overwrite (which removes
// its files, so fewer frames never leave old ones behind) and never replaces --device-file.
bool prepare_out(const std::string& out_dir, const std::string& device_file, bool overwrite) {
  vg::cli::OutputPaths paths(overwrite);
  paths.add_input("--device-file", device_file);
  paths.add_output_folder("--out", out_dir, synth_owns);
  try {
    paths.check();
    paths.clear_folders();
  } catch (const vg::cli::OutputPathError& e) {
    std::cerr << "vg-synth: " << e.what() << "\n";
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  SynthOptions o;
  std::string out_dir;
  bool quiet = false, truth_only = false, overwrite = false;

  CLI::App app{"vg-synth: the synthetic camera (virtual measurement table with ground truth)"};
  app.footer(kExamples);
  add_scene_options(app, o, out_dir);
  add_camera_options(app, o);
  add_motion_options(app, o);
  add_device_options(app, o);
  add_sensor_options(app, o);
  add_effect_options(app, o);
  add_screen_options(app, o);
  vg::synth::RigSpec rig;
  rig.cameras = 0;
  std::vector<std::string> hide;
  add_rig_options(app, rig, hide);
  app.add_flag("--truth-only", truth_only, "Write truth.jsonl and camera.yaml, no images");
  app.add_flag("-q,--quiet", quiet, "No progress on stderr");
  app.add_flag("--overwrite", overwrite, "Replace an earlier run's files in --out");

  if (const auto code = vg::cli::parse_command_line(app, argc, argv)) return *code;

  vg::synth::Scene scene;
  try {
    scene = vg::synth::app::scene_from_options(o);
  } catch (const std::exception& e) {
    std::cerr << "vg-synth: " << e.what() << "\n";
    return 2;
  }
  std::int64_t frames = scene.frame_count();
  if (frames < 0) frames = 300;

  if (rig.cameras == 1) {
    std::cerr << "vg-synth: --rig must be 2 to 4 cameras (0: one camera, no rig), got 1\n";
    return 2;
  }
  if (!hide.empty() && rig.cameras == 0) {
    std::cerr << "vg-synth: --rig-hide needs --rig N\n";
    return 2;
  }
  if (rig.cameras > 0) {
    if (o.size) rig.image_size = scene.camera.image_size();
    return vg::synth::app::write_rig(
        scene, {rig, out_dir, o.device_file, frames, truth_only, quiet, overwrite, hide});
  }

  std::unique_ptr<vg::synth::SyntheticCamera> camera;
  try {
    camera = std::make_unique<vg::synth::SyntheticCamera>(scene);
  } catch (const std::exception& e) {
    std::cerr << "vg-synth: " << e.what() << "\n";
    return 2;
  }

  if (!prepare_out(out_dir, o.device_file, overwrite)) return 2;
  const std::filesystem::path dir(out_dir);
  std::ofstream truth;
  if (!open_outputs(dir, scene, truth)) return 5;

  const auto start = std::chrono::steady_clock::now();
  if (!write_frames(*camera, frames, dir, truth, truth_only, quiet)) return 5;
  if (!quiet) {
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cerr << "vg-synth: wrote " << frames << " frames of scene '" << scene.name << "' to "
              << out_dir << " in " << s << " s\n";
  }
  return 0;
}
