// vg-synth: renders a synthetic camera scene to an image sequence with its ground truth.
// Exit codes: 0 written, 2 bad command line or scene, or --out holding an earlier run (without
// --overwrite), 5 output not writable.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

// GCC 12 reports a false "potential null pointer dereference" inside CLI11's inline helpers.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnull-dereference"
#include <CLI/CLI.hpp>
#pragma GCC diagnostic pop
#include <opencv2/imgcodecs.hpp>

#include "synth_options.hpp"
#include "vg/camera/camera_file.hpp"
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
)";

using vg::synth::app::SynthOptions;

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

// The files vg-synth writes into --out: NNNNN.png, truth.jsonl, camera.yaml.
bool synth_owns(const std::string& name) {
  static const vg::cli::OwnedName frame = vg::cli::numbered_files(5, ".png");
  return name == "truth.jsonl" || name == "camera.yaml" || frame(name);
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

// Creates dir, opens its truth.jsonl into truth and writes its camera.yaml; false after
// reporting what could not be written.
bool open_outputs(const std::filesystem::path& dir, const vg::synth::Scene& scene,
                  std::ofstream& truth) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  truth.open(dir / "truth.jsonl");
  if (ec || !truth) {
    std::cerr << "vg-synth: cannot write to " << dir.string() << (ec ? ": " + ec.message() : "")
              << "\n";
    return false;
  }
  try {
    // What vg-tracker --camera reads: the images were made with this camera.
    vg::camera::write_camera_file((dir / "camera.yaml").string(), scene.camera);
  } catch (const std::exception& e) {
    std::cerr << "vg-synth: " << e.what() << "\n";
    return false;
  }
  return true;
}

// Renders (or, truth_only, only computes the truth of) every frame into dir; false after
// reporting a file it could not write.
bool write_frames(const vg::synth::SyntheticCamera& camera, std::int64_t frames,
                  const std::filesystem::path& dir, std::ofstream& truth, bool truth_only,
                  bool quiet) {
  auto last_report = std::chrono::steady_clock::now();
  for (std::int64_t k = 0; k < frames; ++k) {
    if (truth_only) {
      truth << vg::synth::to_jsonl(camera.truth(k)) << '\n';
    } else {
      const vg::synth::SyntheticFrame f = camera.render(k);
      char name[32];
      std::snprintf(name, sizeof name, "%05lld.png", static_cast<long long>(k));
      if (!cv::imwrite((dir / name).string(), f.image)) {
        std::cerr << "vg-synth: cannot write " << (dir / name).string() << "\n";
        return false;
      }
      truth << vg::synth::to_jsonl(f.truth) << '\n';
    }
    const auto now = std::chrono::steady_clock::now();
    if (!quiet && now - last_report > std::chrono::seconds(1)) {
      std::cerr << "vg-synth: " << (k + 1) << "/" << frames << " frames\r" << std::flush;
      last_report = now;
    }
  }
  truth.flush();
  if (!truth) {
    std::cerr << "vg-synth: writing truth.jsonl failed\n";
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
  app.add_flag("--truth-only", truth_only, "Write truth.jsonl and camera.yaml, no images");
  app.add_flag("-q,--quiet", quiet, "No progress on stderr");
  app.add_flag("--overwrite", overwrite, "Replace an earlier run's files in --out");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }

  vg::synth::Scene scene;
  try {
    scene = vg::synth::app::scene_from_options(o);
  } catch (const std::exception& e) {
    std::cerr << "vg-synth: " << e.what() << "\n";
    return 2;
  }
  std::int64_t frames = scene.frame_count();
  if (frames < 0) frames = 300;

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
