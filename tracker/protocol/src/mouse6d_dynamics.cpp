#include "vg/protocol/mouse6d_dynamics.hpp"

#include <algorithm>
#include <limits>

namespace vg::protocol {
namespace {

std::array<double, 6> outputs(const pose6::Pose6& p) {
  return {p.position_m.x(), p.position_m.y(), p.position_m.z(),
          p.euler_deg.x(),  p.euler_deg.y(),  p.euler_deg.z()};
}

Spread6 spread6(const std::vector<std::array<double, 6>>& v) {
  Spread6 s;
  for (std::size_t a = 0; a < 6; ++a) {
    std::vector<double> column;
    column.reserve(v.size());
    for (const auto& o : v) column.push_back(o[a]);
    s.axis[a] = spread(column);
  }
  return s;
}

synth::Pose static_pose(const StaticCase6& c) {
  return pose_deg(c.euler_deg[0], c.euler_deg[1], c.euler_deg[2], c.position_m);
}

}  // namespace

double Spread6::worst_position_std_m() const {
  return std::max({axis[0].std, axis[1].std, axis[2].std});
}

double Spread6::worst_angle_std_deg() const {
  return std::max({axis[3].std, axis[4].std, axis[5].std});
}

Jitter6 measure_jitter6(const Mouse6dSetup& setup, const StaticCase6& pose, int frames,
                        int settle_frames, const filter::OneEuroPoseParams& params,
                        std::vector<Record6>* records) {
  Jitter6 j;
  j.pose = pose;
  std::vector<std::array<double, 6>> raw, filtered;
  run_mouse6d_frames(setup, synth::static_motion(static_pose(pose), settle_frames + frames), params,
                     [&](const Frame6& f) {
                       if (records) records->push_back(make_record("jitter", pose.name, f));
                       if (f.truth->frame < settle_frames) return;
                       ++j.frames;
                       if (!f.raw || !f.filtered) {
                         ++j.lost;
                         return;
                       }
                       raw.push_back(outputs(*f.raw));
                       filtered.push_back(outputs(*f.filtered));
                     });
  j.raw = spread6(raw);
  j.filtered = spread6(filtered);
  return j;
}

Lag6 measure_lag6(const Mouse6dSetup& setup, const LagSpec6& spec,
                  const filter::OneEuroPoseParams& params, std::vector<Record6>* records) {
  const double fps = 60.0;  // the synthetic camera's rate (Scene::fps)
  const Eigen::Vector3d direction = spec.velocity_mps.normalized();
  const synth::Pose rest =
      pose_deg(spec.euler_deg[0], spec.euler_deg[1], spec.euler_deg[2], spec.start_m);
  const synth::Motion motion(
      "lag", spec.rest_frames + spec.moving_frames, [rest, spec, fps](double frame_time) {
        synth::MotionSample s;
        s.pose = rest;
        const double moving_s = std::max(0.0, frame_time - spec.rest_frames) / fps;
        s.pose.t = spec.start_m + spec.velocity_mps * moving_s;
        return s;
      });
  Lag6 lag;
  lag.prediction_s = params.prediction_s;
  std::vector<std::array<double, 6>> at_rest;
  const std::string name = "prediction " + std::to_string(params.prediction_s * 1e3) + " ms";
  run_mouse6d_frames(setup, motion, params, [&](const Frame6& f) {
    if (records) records->push_back(make_record("lag", name, f));
    if (!f.raw || !f.filtered) {
      ++lag.lost;
      return;
    }
    const std::int64_t k = f.truth->frame;
    if (k < spec.rest_frames) {
      if (k >= spec.rest_frames / 2) at_rest.push_back(outputs(*f.filtered));
      return;
    }
    const Eigen::Vector3d truth = f.truth->pose->t;
    lag.filtered_behind_m.add((truth - f.filtered->position_m).dot(direction));
    lag.raw_behind_m.add((truth - f.raw->position_m).dot(direction));
    lag.added_end_m = (f.raw->position_m - f.filtered->position_m).dot(direction);
    lag.added_m.add(lag.added_end_m);
  });
  lag.static_jitter_std_m = spread6(at_rest).worst_position_std_m();
  return lag;
}

Step6 measure_step6(const Mouse6dSetup& setup, const StepSpec6& spec,
                    const filter::OneEuroPoseParams& params, std::vector<Record6>* records) {
  const synth::Pose rest = static_pose(spec.pose);
  synth::Pose moved = rest;
  moved.t = rest.t + spec.step_m;
  const synth::Motion motion("step", spec.rest_frames + spec.hold_frames,
                             [rest, moved, spec](double frame_time) {
                               synth::MotionSample s;
                               s.pose = frame_time < spec.rest_frames ? rest : moved;
                               return s;
                             });
  Step6 out;
  out.spec = spec;
  std::vector<Eigen::Vector3d> raw, filtered;  // over the hold
  std::vector<Nanos> stamps;
  const std::string name = "step " + std::to_string(spec.step_m.norm() * 1e3) + " mm";
  run_mouse6d_frames(setup, motion, params, [&](const Frame6& f) {
    if (records) records->push_back(make_record("step", name, f));
    if (f.truth->frame < spec.rest_frames) return;
    if (!f.raw || !f.filtered) {
      ++out.lost;
      return;
    }
    raw.push_back(f.raw->position_m);
    filtered.push_back(f.filtered->position_m);
    stamps.push_back(f.truth->stamp_ns);
  });
  if (out.lost > 0 || raw.size() < 4) return out;
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  const std::size_t half = raw.size() / 2;
  for (std::size_t k = half; k < raw.size(); ++k) target += raw[k];
  target /= static_cast<double>(raw.size() - half);
  out.first_error_m = (filtered.front() - target).norm();
  out.raw_worst_m = 0;
  for (const auto& p : raw) out.raw_worst_m = std::max(out.raw_worst_m, (p - target).norm());
  std::size_t settled = filtered.size();  // the first frame from which all stay within
  while (settled > 0 && (filtered[settled - 1] - target).norm() < spec.tolerance_m) --settled;
  if (settled == filtered.size()) return out;
  out.settle_frames = static_cast<int>(settled);
  out.settle_s = static_cast<double>(stamps[settled] - stamps.front()) * 1e-9;
  return out;
}

Resolution6 measure_resolution6(const Mouse6dSetup& setup, const StaticCase6& pose,
                                int frames_per_side) {
  const filter::OneEuroPoseParams unused;
  std::array<double, 6> before_max;
  before_max.fill(-std::numeric_limits<double>::infinity());
  bool before_lost = false;
  run_mouse6d_frames(setup, synth::static_motion(static_pose(pose), frames_per_side), unused,
                     [&](const Frame6& f) {
                       if (!f.raw) {
                         before_lost = true;
                         return;
                       }
                       const auto o = outputs(*f.raw);
                       for (std::size_t a = 0; a < 6; ++a)
                         before_max[a] = std::max(before_max[a], o[a]);
                     });
  Resolution6 r;
  r.pose = pose;
  if (before_lost) return r;
  Mouse6dSetup after = setup;
  after.seed = setup.seed + 1000;  // noise independent of the frames before the step
  const std::vector<double> position_steps{1e-6, 2e-6, 5e-6, 1e-5, 2e-5, 5e-5, 1e-4,
                                           2e-4, 5e-4, 1e-3, 2e-3, 5e-3, 1e-2};
  const std::vector<double> angle_steps{0.001, 0.002, 0.005, 0.01, 0.02, 0.05,
                                        0.1,   0.2,   0.5,   1.0,  2.0,  5.0};
  for (std::size_t a = 0; a < 6; ++a) {
    for (double step : a < 3 ? position_steps : angle_steps) {
      StaticCase6 moved = pose;
      if (a < 3)
        moved.position_m[static_cast<Eigen::Index>(a)] += step;
      else
        moved.euler_deg[a - 3] += step;
      double after_min = std::numeric_limits<double>::infinity();
      bool lost = false;
      run_mouse6d_frames(after, synth::static_motion(static_pose(moved), frames_per_side), unused,
                         [&](const Frame6& f) {
                           if (!f.raw)
                             lost = true;
                           else
                             after_min = std::min(after_min, outputs(*f.raw)[a]);
                         });
      if (!lost && after_min > before_max[a]) {
        r.step[a] = step;
        break;
      }
    }
  }
  return r;
}

}  // namespace vg::protocol
