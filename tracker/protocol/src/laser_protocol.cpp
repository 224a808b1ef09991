#include "vg/protocol/laser_protocol.hpp"

#include <time.h>

#include <cmath>
#include <numbers>
#include <sstream>

#include "vg/synth/projected_screen.hpp"

namespace vg::protocol {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

using LaserPath = std::function<std::optional<cv::Point2d>(std::int64_t)>;

double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// The laser on grid point (i, j) of an n x n split of the screen (cell centres).
cv::Point2d grid_point(const LaserSetup& s, int n, int k) {
  const double w = s.processing.screen_width, h = s.processing.screen_height;
  return {w * ((k % n) + 0.5) / n, h * ((k / n) + 0.5) / n};
}

ScreenCalibrationError corner_error(const synth::Scene& scene, const device::LaserProcessor& p) {
  ScreenCalibrationError e;
  if (!p.calibrated() || !scene.screen) return e;
  e.found = true;
  double worst = 0, sum2 = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    const double d = cv::norm(p.screen()->corners_px[i] - scene.screen->corners_px[i]);
    worst = std::max(worst, d);
    sum2 += d * d;
  }
  e.worst_px = worst;
  e.rms_px = std::sqrt(sum2 / 4);
  e.lens_estimated = p.screen()->lens_estimated;
  e.plumb_k1 = p.screen()->plumb_k1;
  return e;
}

// The processing, with the scene camera's true model when the setup gives a camera file.
device::LaserProcessing processing_of(const LaserSetup& setup, const synth::Scene& scene) {
  device::LaserProcessing p = setup.processing;
  if (setup.camera_file) p.camera = device::CameraSource::from_model(scene.camera, "true lens");
  return p;
}

// Renders and processes every frame; `visit(truth, result)` sees the frames after the
// screen calibration.
template <class Visit>
ScreenCalibrationError run_scene(const LaserSetup& setup, LaserPath laser, std::int64_t frames,
                                 Visit visit) {
  const synth::SyntheticCamera camera(laser_scene(setup, std::move(laser), frames));
  device::LaserProcessor processor(processing_of(setup, camera.scene()));
  for (std::int64_t k = 0; k < frames; ++k) {
    const synth::SyntheticFrame f = camera.render(k);
    const device::LaserResult r = processor.process(Frame{f.image, k, f.truth.stamp_ns, {}});
    if (k >= setup.processing.calibration_frames) visit(f.truth, r);
  }
  return corner_error(camera.scene(), processor);
}

LaserSetup setup_with_level(LaserSetup s, double level_dn) {
  s.screen_level_dn = level_dn;
  return s;
}

void record(LaserRecords* records, const std::string& measure, const LaserSetup& setup,
            const synth::FrameTruth& t, const device::LaserResult& r) {
  if (!records) return;
  LaserRecord rec;
  rec.measure = measure;
  rec.setup = setup.label();
  rec.frame = t.frame;
  rec.laser_on = t.cursor && t.cursor->laser_on;
  if (rec.laser_on) rec.true_px = t.cursor->screen_px;
  rec.cursor = r.cursor_px.has_value();
  if (rec.cursor) rec.cursor_px = *r.cursor_px;
  records->push_back(rec);
}

// One frame with the laser on the screen: its cursor's error, or a miss.
void score(LaserAccuracy& a, const synth::FrameTruth& t, const device::LaserResult& r) {
  ++a.frames;
  if (!r.cursor_px) {
    ++a.missed;
    return;
  }
  const cv::Point2d e = *r.cursor_px - t.cursor->screen_px;
  a.x.add(e.x);
  a.y.add(e.y);
  a.dist.add(std::hypot(e.x, e.y));
}

LaserAccuracy grid_accuracy(const LaserSetup& setup, int n, int frames_per_point,
                            LaserRecords* records, const std::string& measure) {
  const int calib = setup.processing.calibration_frames;
  LaserAccuracy a;
  const LaserPath path = [setup, n, frames_per_point, calib](std::int64_t k) {
    return std::optional<cv::Point2d>(
        grid_point(setup, n, static_cast<int>((k - calib) / frames_per_point)));
  };
  a.screen = run_scene(setup, path, calib + static_cast<std::int64_t>(n) * n * frames_per_point,
                       [&](const synth::FrameTruth& t, const device::LaserResult& r) {
                         record(records, measure, setup, t, r);
                         score(a, t, r);
                       });
  return a;
}

}  // namespace

std::string LaserSetup::label() const {
  std::ostringstream os;
  os << off_axis_deg << "° off-axis, ambient " << ambient_dn << " DN";
  if (!distractors.empty()) os << ", " << distractors.size() << " distractors";
  return os.str();
}

synth::Scene laser_scene(const LaserSetup& setup, LaserPath laser, std::int64_t frames) {
  synth::Scene s;
  s.name = "protocol-laser";
  s.camera = camera::from_fov(setup.width, setup.height, setup.hfov_deg * kDeg, setup.distortion);
  s.sensor.read_noise_dn = setup.read_noise_dn;
  s.sensor.ambient_dn = setup.ambient_dn;
  // The screen turned about its vertical axis: the camera sees it off_axis_deg from its normal.
  const synth::Pose pose =
      synth::Pose::from_euler_deg(0.0, setup.off_axis_deg, 0.0, {0.0, 0.0, setup.distance_m});
  s.screen =
      synth::screen_from_rectangle(s.camera, pose, setup.screen_width_m, setup.screen_height_m);
  s.screen->level_dn = setup.screen_level_dn;
  s.screen->content_contrast = setup.content_contrast;
  s.screen->screen_width = setup.processing.screen_width;
  s.screen->screen_height = setup.processing.screen_height;
  s.screen_white_frames = setup.processing.calibration_frames;
  s.laser_path = std::move(laser);
  s.distractors = setup.distractors;
  s.motion = synth::static_motion(synth::Pose{}, frames);
  s.seed = setup.seed;
  return s;
}

LaserAccuracy measure_laser_accuracy(const LaserSetup& setup, int frames_per_point,
                                     LaserRecords* records) {
  return grid_accuracy(setup, 5, frames_per_point, records, "accuracy");
}

LaserJitter measure_laser_jitter(const LaserSetup& setup, int frames, LaserRecords* records) {
  const cv::Point2d at(0.3 * setup.processing.screen_width, 0.6 * setup.processing.screen_height);
  std::vector<double> xs, ys;
  LaserJitter j;
  run_scene(
      setup, [at](std::int64_t) { return std::optional<cv::Point2d>(at); },
      setup.processing.calibration_frames + frames,
      [&](const synth::FrameTruth& t, const device::LaserResult& r) {
        record(records, "jitter", setup, t, r);
        ++j.frames;
        if (!r.cursor_px) {
          ++j.missed;
          return;
        }
        xs.push_back(r.cursor_px->x);
        ys.push_back(r.cursor_px->y);
      });
  j.x = spread(xs);
  j.y = spread(ys);
  return j;
}

LaserRate measure_laser_rate(const LaserSetup& setup, int frames, int repeats) {
  const int calib = setup.processing.calibration_frames;
  // The laser sweeps the inner 80 % of the screen (the synth's laser scene path).
  const double w = setup.processing.screen_width, h = setup.processing.screen_height;
  const synth::SyntheticCamera camera(laser_scene(
      setup,
      [w, h](std::int64_t k) {
        const double phase = 2.0 * std::numbers::pi * static_cast<double>(k) / 120.0;
        return std::optional<cv::Point2d>(cv::Point2d(w * (0.5 + 0.4 * std::sin(3.0 * phase + 0.5)),
                                                      h * (0.5 + 0.4 * std::sin(2.0 * phase))));
      },
      calib + frames));
  device::LaserProcessor processor(processing_of(setup, camera.scene()));
  std::vector<Frame> cursor_frames;
  for (std::int64_t k = 0; k < calib + frames; ++k) {
    Frame f{camera.render(k).image, k, 0, {}};
    if (k < calib)
      processor.process(f);
    else
      cursor_frames.push_back(std::move(f));
  }
  LaserRate r;
  int tracked = 0;
  const double t0 = thread_cpu_s();
  for (int rep = 0; rep < repeats; ++rep)
    for (const Frame& f : cursor_frames) tracked += processor.process(f).cursor_px.has_value();
  const double cpu = thread_cpu_s() - t0;
  r.frames = repeats * static_cast<int>(cursor_frames.size());
  r.cpu_us_per_frame = r.frames > 0 ? 1e6 * cpu / r.frames : kNaN;
  r.frames_per_s = cpu > 0 ? r.frames / cpu : kNaN;
  if (tracked != r.frames) r.frames_per_s = kNaN;  // a rate of lost frames is no rate
  return r;
}

std::vector<OffAxisRow> measure_off_axis(const LaserSetup& setup, double max_deg, double step_deg) {
  std::vector<OffAxisRow> rows;
  for (double a = 0; a <= max_deg + 1e-9; a += step_deg) {
    LaserSetup s = setup;
    s.off_axis_deg = a;
    OffAxisRow row;
    row.off_axis_deg = a;
    try {
      row.accuracy = grid_accuracy(s, 3, 1, nullptr, "off-axis");
    } catch (const std::invalid_argument&) {
      // The screen no longer projects as a convex quadrilateral in front of the camera.
    }
    rows.push_back(row);
  }
  return rows;
}

std::vector<LensRow> measure_laser_lens(const LaserSetup& setup,
                                        const std::vector<double>& distortion) {
  LaserSetup plain = setup;
  plain.content_contrast = 0;
  std::ostringstream name;
  name << "k1 = " << (distortion.empty() ? 0.0 : distortion[0]);
  std::vector<LensRow> rows;
  const auto run = [&](std::string lens, std::vector<double> d, bool file, bool estimate) {
    LaserSetup s = plain;
    s.distortion = std::move(d);
    s.camera_file = file;
    s.processing.estimate_lens = estimate;
    rows.push_back({std::move(lens), grid_accuracy(s, 9, 1, nullptr, "lens")});
  };
  run("ideal", {}, false, true);
  run(name.str() + ", no lens model", distortion, false, false);
  run(name.str() + ", self-calibrated from the sides", distortion, false, true);
  run(name.str() + ", camera file", distortion, true, true);
  return rows;
}

std::vector<SusceptibilityRow> measure_laser_susceptibility(const LaserSetup& setup) {
  std::vector<SusceptibilityRow> rows;
  auto run = [&](const std::string& condition, LaserSetup s) {
    SusceptibilityRow row;
    row.condition = condition;
    row.accuracy = grid_accuracy(s, 5, 1, nullptr, "susceptibility");
    // The same light with the laser off: any cursor is a false one.
    const int off = 30;
    run_scene(
        s, [](std::int64_t) { return std::optional<cv::Point2d>(); },
        s.processing.calibration_frames + off,
        [&](const synth::FrameTruth&, const device::LaserResult& r) {
          ++row.laser_off_frames;
          row.false_cursors += r.cursor_px.has_value();
        });
    rows.push_back(row);
  };
  for (const auto& [name, dn] :
       std::vector<std::pair<std::string, double>>{{"dark room (ambient 0 DN)", 0.0},
                                                   {"indoor (ambient 6 DN)", 6.0},
                                                   {"bright room (ambient 30 DN)", 30.0},
                                                   {"very bright (ambient 60 DN)", 60.0},
                                                   {"sunlit (ambient 120 DN)", 120.0}}) {
    LaserSetup s = setup;
    s.ambient_dn = dn;
    run(name, s);
  }
  // Distractors: three lamps beside the screen (saturating, like the laser) and a reflection on
  // the screen (a dim glint 40 DN above the white).
  const synth::Scene scene = laser_scene(setup, {}, 1);
  const double w = setup.processing.screen_width, h = setup.processing.screen_height;
  LaserSetup lamps = setup;
  for (const cv::Point2d sp : {cv::Point2d(-0.08 * w, 0.2 * h), cv::Point2d(1.08 * w, 0.5 * h),
                               cv::Point2d(0.5 * w, 1.1 * h)}) {
    const cv::Point2d c = scene.screen->to_camera(sp);
    lamps.distractors.push_back({c.x, c.y, 5.0, 600.0, 0.05, 0.0});
  }
  run("3 lamps beside the screen", lamps);
  LaserSetup glint = setup;
  const cv::Point2d g = scene.screen->to_camera({0.62 * w, 0.38 * h});
  glint.distractors.push_back({g.x, g.y, 3.0, 40.0, 0.0, 0.0});
  run("a dim reflection on the screen (+40 DN)", glint);
  return rows;
}

std::vector<RoomChange> default_room_changes() {
  std::vector<RoomChange> c(10);
  c[0].name = "lights switched on (ambient 6 -> 30 DN)";
  c[0].ambient_after_dn = 30;
  c[1].name = "lights on, then a white slide (6 -> 30 DN)";
  c[1].ambient_after_dn = 30;
  c[1].contrast_after = 0;
  c[2].name = "dark slide -> white slide (indoor)";
  c[2].level_before_dn = 40;
  c[2].contrast_after = 0;
  c[3].name = "dark slide -> white slide, lights on (6 -> 30 DN)";
  c[3].level_before_dn = 40;
  c[3].ambient_after_dn = 30;
  c[3].contrast_after = 0;
  c[4].name = "lights switched off (ambient 30 -> 0 DN)";
  c[4].ambient_before_dn = 30;
  c[4].ambient_after_dn = 0;
  c[5].name = "blinds opened (ambient 6 -> 45 DN)";
  c[5].ambient_after_dn = 45;
  c[5].usable_after = false;
  c[6].name = "sunlight (ambient 6 -> 60 DN)";
  c[6].ambient_after_dn = 60;
  c[6].usable_after = false;
  // A dark slide whose only bright part is a small white icon (0.3 % of the screen): the
  // background quantile does not see it.
  for (std::size_t i : {7U, 8U}) {
    c[i].level_after_dn = 40;
    c[i].icon_after_px = 24;
  }
  c[7].name = "dark slide with a small white icon (indoor)";
  c[8].name = "dark slide with a small white icon, lights on (6 -> 30 DN)";
  c[8].ambient_after_dn = 30;
  // The same icon on a light grey slide (the quantile sees the grey, not the icon).
  c[9].name = "grey slide (140 DN) with a small white icon, lights on (6 -> 30 DN)";
  c[9].level_after_dn = 140;
  c[9].contrast_after = 0;
  c[9].icon_after_px = 24;
  c[9].ambient_after_dn = 30;
  return c;
}

RoomChangeRow measure_room_change(const LaserSetup& setup, const RoomChange& change) {
  const int calib = setup.processing.calibration_frames;
  const std::int64_t at = calib + 10, on_after = at + 30, end = on_after + 25;
  const LaserPath path = [&setup, calib, at, on_after](std::int64_t k) {
    if (k < at)
      return std::optional<cv::Point2d>(grid_point(setup, 5, static_cast<int>(k - calib)));
    if (k < on_after) return std::optional<cv::Point2d>();
    return std::optional<cv::Point2d>(grid_point(setup, 5, static_cast<int>(k - on_after)));
  };
  LaserSetup before = setup, after = setup;
  before.ambient_dn = change.ambient_before_dn;
  before.screen_level_dn = change.level_before_dn;
  before.content_contrast = change.contrast_before;
  after.ambient_dn = change.ambient_after_dn;
  after.screen_level_dn = change.level_after_dn;
  after.content_contrast = change.contrast_after;
  if (change.icon_after_px > 0) {
    const cv::Point2d icon = laser_scene(setup, {}, 1).screen->to_camera(grid_point(setup, 5, 6));
    after.distractors.push_back(
        {icon.x, icon.y, change.icon_after_px, 170.0 - change.level_after_dn, 0.0, 0.0});
  }
  // The calibration image is the projector's full white whatever the slide: level 170.
  const synth::SyntheticCamera calibration(laser_scene(setup_with_level(before, 170.0), path, end));
  const synth::SyntheticCamera cam_before(laser_scene(before, path, end));
  const synth::SyntheticCamera cam_after(laser_scene(after, path, end));
  device::LaserProcessor processor(setup.processing);
  RoomChangeRow row;
  row.change = change;
  for (std::int64_t k = 0; k < end; ++k) {
    const synth::SyntheticCamera& cam = k < calib ? calibration : k < at ? cam_before : cam_after;
    const synth::SyntheticFrame f = cam.render(k);
    const device::LaserResult r = processor.process(Frame{f.image, k, f.truth.stamp_ns, {}});
    if (k < calib) continue;
    if (k < at) {
      score(row.before, f.truth, r);
      row.threshold_before = r.spot_threshold;
      continue;
    }
    row.washed_out_frames += r.washed_out;
    row.threshold_after = r.spot_threshold;
    if (k < on_after) {
      ++row.laser_off_frames;
      row.false_cursors += r.cursor_px.has_value();
    } else {
      score(row.after, f.truth, r);
    }
  }
  row.screen_found = processor.calibrated();
  return row;
}

std::vector<RoomChangeRow> measure_room_changes(const LaserSetup& setup) {
  std::vector<RoomChangeRow> rows;
  for (const RoomChange& c : default_room_changes()) rows.push_back(measure_room_change(setup, c));
  return rows;
}

}  // namespace vg::protocol
