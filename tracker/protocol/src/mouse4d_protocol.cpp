#include "vg/protocol/mouse4d_protocol.hpp"
#include "setup_scene.hpp"

#include <cmath>
#include <ctime>
#include <numbers>
#include <random>
#include <sstream>

#include "vg/camera/camera_model.hpp"
#include "vg/pose4/pinhole_model.hpp"
#include "vg/pose4/thesis_model.hpp"

namespace vg::protocol {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

synth::Motion motion_of(std::function<synth::Pose(std::int64_t)> pose_of, std::int64_t frames) {
  return synth::Motion("protocol", frames, [pose_of](double t) {
    return synth::MotionSample{pose_of(static_cast<std::int64_t>(std::floor(std::max(0.0, t)))),
                               false};
  });
}

synth::Pose pose_at(cv::Vec3d p, double roll_rad) {
  return synth::Pose::from_euler(0.0, 0.0, roll_rad, {p[0], p[1], p[2]});
}

struct Processed {
  synth::FrameTruth truth;
  pose4::Result result;
};

// Renders and processes every frame of a scene, handing each to `visit`.
template <class Visit>
void run_scene(const Mouse4dSetup& setup, synth::Motion motion, Visit visit) {
  const synth::SyntheticCamera camera(mouse4d_scene(setup, std::move(motion)));
  device::Mouse4dProcessor processor(make_model(setup), setup.processing);
  for (std::int64_t k = 0; k < camera.scene().frame_count(); ++k) {
    synth::SyntheticFrame f = camera.render(k);
    visit(Processed{std::move(f.truth), processor.process(f.image)});
  }
}

void record(Records* records, const std::string& measure, const Mouse4dSetup& setup,
            const Processed& p) {
  if (!records) return;
  FrameRecord r;
  r.measure = measure;
  r.setup = setup.label();
  r.frame = p.truth.frame;
  r.true_position_m = true_position(p.truth);
  r.true_roll_deg = true_roll_rad(p.truth) / kDeg;
  r.tracking = p.result.tracking();
  if (r.tracking) {
    r.position_m = p.result.pose->position_m;
    r.roll_deg = p.result.pose->roll_rad / kDeg;
  }
  records->push_back(r);
}

bool full_range(const Mouse4dSetup& s) {
  return s.processing.device.marked != pose4::MarkedLed::None;
}

}  // namespace

device::Mouse4dProcessing protocol_mouse4d_processing() {
  device::Mouse4dProcessing p = device::default_mouse4d_processing();
  p.device.led_diameter_m = 0.003;
  p.filter = filter::PoseFilterKind::None;  // Table 4.1 measures the raw pose
  return p;
}

std::string Mouse4dSetup::label() const {
  std::ostringstream os;
  os << (model == Pose4ModelKind::Thesis ? "thesis model" : "calibrated") << ", ";
  write_lens_label(os, lens, k1);
  return os.str();
}

synth::Scene mouse4d_scene(const Mouse4dSetup& setup, synth::Motion motion) {
  synth::Scene s = setup_scene("protocol-mouse4d", setup, std::move(motion));
  s.device = synth::mouse4d_device(setup.processing.device.marked == pose4::MarkedLed::B);
  return s;
}

std::shared_ptr<const pose4::Pose4Model> make_model(const Mouse4dSetup& setup) {
  const double baseline = setup.processing.device.baseline_m;
  if (setup.model == Pose4ModelKind::Thesis)
    return std::make_shared<pose4::ThesisModel>(setup.width, setup.height, setup.hfov_deg * kDeg,
                                                baseline);
  return std::make_shared<pose4::PinholeModel>(mouse4d_scene(setup, synth::Motion{}).camera,
                                               baseline);
}

cv::Vec3d true_position(const synth::FrameTruth& truth) {
  if (!truth.pose) return {kNaN, kNaN, kNaN};
  return {truth.pose->t.x(), truth.pose->t.y(), truth.pose->t.z()};
}

double true_roll_rad(const synth::FrameTruth& truth) {
  if (!truth.pose) return kNaN;
  return std::atan2(truth.pose->R(1, 0), truth.pose->R(0, 0));
}

double roll_error_rad(double estimate, double truth, bool full) {
  const double period = full ? 2 * std::numbers::pi : std::numbers::pi;
  double e = std::fmod(estimate - truth, period);
  if (e > period / 2) e -= period;
  if (e <= -period / 2) e += period;
  return e;
}

synth::GridSpec accuracy_grid(std::vector<double> depths_m, double roll_deg, int frames_per_point) {
  synth::GridSpec g;
  g.points = 5;
  // The device (100 mm) stays inside the 37-degree view at 0.9 m with room to spare.
  g.half_extent_x_m = 0.20;
  g.half_extent_y_m = 0.15;
  g.depths_m = std::move(depths_m);
  g.rz_deg = roll_deg;
  g.frames_per_point = frames_per_point;
  return g;
}

Accuracy4 measure_accuracy(const Mouse4dSetup& setup, const synth::GridSpec& grid,
                           Records* records) {
  Accuracy4 a;
  const bool full = full_range(setup);
  run_scene(setup, synth::grid_motion(grid), [&](const Processed& p) {
    ++a.frames;
    record(records, "accuracy", setup, p);
    if (!p.result.tracking()) {
      ++a.lost;
      return;
    }
    const cv::Vec3d t = true_position(p.truth);
    const cv::Vec3d e = p.result.pose->position_m - t;
    a.x.add(e[0]);
    a.y.add(e[1]);
    a.z.add(e[2]);
    (std::abs(t[0]) < 1e-9 && std::abs(t[1]) < 1e-9 ? a.z_centred : a.z_off_centre).add(e[2]);
    a.roll.add(roll_error_rad(p.result.pose->roll_rad, true_roll_rad(p.truth), full) / kDeg);
  });
  return a;
}

Jitter4 measure_jitter(const Mouse4dSetup& setup, cv::Vec3d position_m, int frames,
                       Records* records) {
  std::vector<double> x, y, z, roll;
  Jitter4 j;
  run_scene(setup, synth::static_motion(pose_at(position_m, 0.0), frames), [&](const Processed& p) {
    record(records, "jitter", setup, p);
    if (!p.result.tracking()) {
      ++j.lost;
      return;
    }
    x.push_back(p.result.pose->position_m[0]);
    y.push_back(p.result.pose->position_m[1]);
    z.push_back(p.result.pose->position_m[2]);
    roll.push_back(p.result.pose->roll_rad / kDeg);
  });
  j.x = spread(x);
  j.y = spread(y);
  j.z = spread(z);
  j.roll = spread(roll);
  return j;
}

Resolution4 measure_resolution(const Mouse4dSetup& setup, cv::Vec3d position_m,
                               int frames_per_side) {
  const int k = frames_per_side;
  // Output of one axis (0..2 position in m, 3 roll in deg) over k frames before and k after.
  auto resolved = [&](int axis, double step) {
    cv::Vec3d moved = position_m;
    double roll = 0;
    if (axis < 3)
      moved[axis] += step;
    else
      roll = step * kDeg;
    auto pose_of = [&, moved, roll](std::int64_t f) {
      return f < k ? pose_at(position_m, 0.0) : pose_at(moved, roll);
    };
    double before_max = -1e300, after_min = 1e300;
    bool lost = false;
    run_scene(setup, motion_of(pose_of, 2 * k), [&](const Processed& p) {
      if (!p.result.tracking()) {
        lost = true;
        return;
      }
      const double v = axis < 3 ? p.result.pose->position_m[axis] : p.result.pose->roll_rad / kDeg;
      if (p.truth.frame < k)
        before_max = std::max(before_max, v);
      else
        after_min = std::min(after_min, v);
    });
    return !lost && after_min > before_max;
  };
  const std::vector<double> pos_steps{1e-5, 2e-5, 5e-5, 1e-4, 2e-4, 5e-4, 1e-3, 2e-3, 5e-3};
  const std::vector<double> roll_steps{0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0};
  Resolution4 r;
  double* out[4] = {&r.x_m, &r.y_m, &r.z_m, &r.roll_deg};
  for (int axis = 0; axis < 4; ++axis)
    for (double s : axis < 3 ? pos_steps : roll_steps)
      if (resolved(axis, s)) {
        *out[axis] = s;
        break;
      }
  return r;
}

Range4 measure_range(const Mouse4dSetup& setup) {
  const double diagonal = std::atan2(setup.height, setup.width);
  auto holds = [&](double z, double roll) {
    bool ok = true;
    run_scene(setup, synth::static_motion(pose_at({0, 0, z}, roll), 2), [&](const Processed& p) {
      ok = ok && p.result.tracking() &&
           std::abs(p.result.pose->position_m[2] - z) <= std::max(0.002, 0.01 * z);
    });
    return ok;
  };
  Range4 r;
  auto min_z = [&](double roll) {
    double best = kNaN;
    for (double z = 0.30; z >= 0.0999; z -= 0.005) {
      if (!holds(z, roll)) break;
      best = z;
    }
    return best;
  };
  r.min_z_m = min_z(0.0);
  r.min_z_diagonal_m = min_z(diagonal);
  for (double z = 1.0; z <= 6.001; z += 0.1) {
    if (!holds(z, 0.0)) break;
    r.max_z_m = z;
  }
  return r;
}

Rate measure_rate(const Mouse4dSetup& setup, int frames) {
  // A hand moving smoothly at 1 m (ROI tracking needs continuity; a grid jumps).
  synth::LissajousSpec path;
  path.centre = pose_at({0, 0, 1.0}, 0.0);
  path.amplitude_m = {0.15, 0.1, 0.1};
  path.angle_amplitude_deg = {0.0, 0.0, 40.0};
  path.period_frames = 600;
  const synth::SyntheticCamera camera(mouse4d_scene(setup, synth::lissajous_motion(path, frames)));
  std::vector<cv::Mat> images;
  for (int k = 0; k < frames; ++k) images.push_back(camera.render(k).image);
  device::Mouse4dProcessor processor(make_model(setup), setup.processing);
  // CPU time of this thread: the figure for one core, whatever else the machine is running.
  auto cpu_now = [] {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
  };
  int processed = 0, tracked = 0;
  const double start = cpu_now();
  double elapsed = 0;
  do {
    for (const cv::Mat& im : images) tracked += processor.process(im).tracking(), ++processed;
    elapsed = cpu_now() - start;
  } while (elapsed < 0.3);
  Rate r;
  r.frames = processed;
  r.frames_per_s = processed / elapsed;
  r.us_per_frame = 1e6 * elapsed / processed;
  r.tracked_fraction = static_cast<double>(tracked) / processed;
  r.full_search_fraction = static_cast<double>(processor.full_searches()) / processed;
  return r;
}

std::vector<Susceptibility> measure_susceptibility(const Mouse4dSetup& base) {
  struct Condition {
    std::string name;
    double ambient_dn;
    int lamps;     // large distractors (20 px discs)
    int led_like;  // distractors that look like an LED
  };
  const std::vector<Condition> conditions{
      {"dark room (ambient 6 DN)", 6, 0, 0}, {"ambient 40 DN", 40, 0, 0},
      {"ambient 80 DN", 80, 0, 0},           {"ambient 160 DN", 160, 0, 0},
      {"2 lamps (20 px discs)", 6, 2, 0},    {"1 LED-like light", 6, 0, 1},
      {"3 LED-like lights", 6, 0, 3}};
  std::vector<Susceptibility> out;
  for (const Condition& c : conditions) {
    Mouse4dSetup setup = base;
    setup.processing.adaptive_threshold = true;
    synth::Scene scene = mouse4d_scene(setup, synth::grid_motion(accuracy_grid({1.0}, 0.0, 1)));
    scene.sensor.ambient_dn = c.ambient_dn;
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(20, setup.width - 20), v(20, setup.height - 20);
    for (int i = 0; i < c.lamps; ++i) scene.distractors.push_back({u(rng), v(rng), 20.0, 250.0});
    for (int i = 0; i < c.led_like; ++i) scene.distractors.push_back({u(rng), v(rng), 3.0, 230.0});
    const synth::SyntheticCamera camera(scene);
    device::Mouse4dProcessor processor(make_model(setup), setup.processing);
    Susceptibility s;
    s.condition = c.name;
    for (std::int64_t k = 0; k < camera.scene().frame_count(); ++k) {
      const synth::SyntheticFrame f = camera.render(k);
      const pose4::Result r = processor.process(f.image);
      ++s.frames;
      if (!r.tracking()) continue;
      ++s.tracked;
      const double e = cv::norm(r.pose->position_m - true_position(f.truth));
      s.worst_error_m = std::max(s.worst_error_m, e);
      if (e > 0.005) ++s.wrong;
    }
    out.push_back(s);
  }
  return out;
}

}  // namespace vg::protocol
