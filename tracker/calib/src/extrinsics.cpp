#include "vg/calib/extrinsics.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include "bundle_adjustment.hpp"

namespace vg::calib {
namespace {

Eigen::Matrix3d nearest_rotation(const Eigen::Matrix3d& m) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1 : 1;
  return svd.matrixU() * d * svd.matrixV().transpose();
}

double angle_between(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

// An instant: a view of the first camera and the matching view of each other camera (index
// into that camera's views, -1 when it has none within the gap).
struct Instant {
  std::size_t first{0};
  std::vector<int> view_of;  // per camera (entry 0: `first`)
};

// Per camera, its views' indices sorted by stamp.
std::vector<std::size_t> by_stamp(const CameraViews& c) {
  std::vector<std::size_t> order(c.views.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return c.views[a].capture_ns < c.views[b].capture_ns;
  });
  return order;
}

// The view of `c` nearest `stamp` within `gap`, -1 if none.
int nearest_view(const CameraViews& c, const std::vector<std::size_t>& order, std::int64_t stamp,
                 std::int64_t gap) {
  const auto it =
      std::lower_bound(order.begin(), order.end(), stamp,
                       [&](std::size_t i, std::int64_t s) { return c.views[i].capture_ns < s; });
  int best = -1;
  std::int64_t best_gap = gap + 1;
  for (auto j = it == order.begin() ? it : it - 1; j != order.end() && j <= it; ++j) {
    const std::int64_t g = std::llabs(c.views[*j].capture_ns - stamp);
    if (g < best_gap) best = static_cast<int>(*j), best_gap = g;
  }
  return best;
}

// Instants at which the first camera has a single-view pose and another camera has one too.
std::vector<Instant> match(const std::vector<CameraViews>& cams, std::int64_t gap) {
  std::vector<std::vector<std::size_t>> orders;
  for (const auto& c : cams) orders.push_back(by_stamp(c));
  std::vector<Instant> out;
  for (const std::size_t i : orders[0]) {
    const CameraView& v0 = cams[0].views[i];
    if (!v0.device_pose) continue;
    Instant inst{i, {static_cast<int>(i)}};
    inst.view_of.resize(cams.size(), -1);
    bool shared = false;
    for (std::size_t k = 1; k < cams.size(); ++k) {
      const int j = nearest_view(cams[k], orders[k], v0.capture_ns, gap);
      if (j >= 0 && cams[k].views[static_cast<std::size_t>(j)].device_pose) {
        inst.view_of[k] = j;
        shared = true;
      }
    }
    if (shared) out.push_back(std::move(inst));
  }
  return out;
}

std::vector<int> shared_counts(const std::vector<CameraViews>& cams,
                               const std::vector<Instant>& instants) {
  std::vector<int> n(cams.size(), 0);
  for (const auto& inst : instants)
    for (std::size_t k = 0; k < cams.size(); ++k) n[k] += inst.view_of[k] >= 0;
  return n;
}

void require_overlap(const std::vector<CameraViews>& cams, const std::vector<int>& shared,
                     int needed) {
  for (std::size_t k = 1; k < cams.size(); ++k)
    if (shared[k] < needed)
      throw ExtrinsicsError("camera " + cams[k].id + " sees the device at the same time as " +
                            cams[0].id + " at " + std::to_string(shared[k]) + " instants, " +
                            std::to_string(needed) +
                            " needed: the views do not overlap enough (move the device through "
                            "the field that both cameras see)");
}

RigidPose inverse(const RigidPose& p) {
  return {p.rotation.transpose(), -(p.rotation.transpose() * p.translation)};
}

RigidPose compose(const RigidPose& a, const RigidPose& b) {
  return {a.rotation * b.rotation, a.rotation * b.translation + a.translation};
}

// Step 2: camera k in camera 0's frame from every instant both have a pose.
RigidPose initial_camera(const std::vector<CameraViews>& cams, const std::vector<Instant>& inst,
                         std::size_t k) {
  std::vector<RigidPose> samples;
  for (const auto& in : inst) {
    if (in.view_of[k] < 0) continue;
    const RigidPose& p0 = *cams[0].views[in.first].device_pose;
    const RigidPose& pk = *cams[k].views[static_cast<std::size_t>(in.view_of[k])].device_pose;
    samples.push_back(compose(p0, inverse(pk)));
  }
  return robust_mean(samples);
}

// Up to `most` instants spread evenly over `all`.
std::vector<Instant> spread(const std::vector<Instant>& all, int most) {
  if (static_cast<int>(all.size()) <= most) return all;
  std::vector<Instant> out;
  for (int i = 0; i < most; ++i)
    out.push_back(all[static_cast<std::size_t>(i) * all.size() / static_cast<std::size_t>(most)]);
  return out;
}

detail::BaProblem problem_of(const std::vector<CameraViews>& cams, const std::vector<Instant>& inst,
                             std::vector<RigidPose> rig) {
  detail::BaProblem p;
  p.cameras = std::move(rig);
  for (std::size_t i = 0; i < inst.size(); ++i) {
    p.instants.push_back(*cams[0].views[inst[i].first].device_pose);
    for (std::size_t k = 0; k < cams.size(); ++k) {
      if (inst[i].view_of[k] < 0) continue;
      for (const auto& pt : cams[k].views[static_cast<std::size_t>(inst[i].view_of[k])].points)
        p.observations.push_back(
            {static_cast<int>(i), static_cast<int>(k), pt.model_m, pt.normalised, pt.sigma});
    }
  }
  return p;
}

void fill_statistics(const detail::BaProblem& p, ExtrinsicsResult& out) {
  std::vector<double> sum_n(out.cameras.size(), 0), sum_s(out.cameras.size(), 0);
  Eigen::Vector2d r;
  for (const auto& o : p.observations) {
    if (!detail::residual(p, o, r)) continue;
    const auto k = static_cast<std::size_t>(o.camera);
    ++out.cameras[k].residuals;
    sum_s[k] += r.squaredNorm();
    sum_n[k] += r.squaredNorm() * o.sigma * o.sigma;
  }
  for (std::size_t k = 0; k < out.cameras.size(); ++k) {
    const double n = std::max(1, 2 * out.cameras[k].residuals);
    out.cameras[k].rms_normalised = std::sqrt(sum_n[k] / n);
    out.cameras[k].rms_sigma = std::sqrt(sum_s[k] / n);
    out.cameras[k].pose = p.cameras[k];
  }
}

}  // namespace

RigidPose robust_mean(const std::vector<RigidPose>& poses) {
  if (poses.empty()) throw ExtrinsicsError("no pose to average");
  const auto mean_of = [&](const std::vector<bool>& keep) {
    Eigen::Matrix3d sum_r = Eigen::Matrix3d::Zero();
    Eigen::Vector3d sum_t = Eigen::Vector3d::Zero();
    int n = 0;
    for (std::size_t i = 0; i < poses.size(); ++i)
      if (keep[i]) sum_r += poses[i].rotation, sum_t += poses[i].translation, ++n;
    return RigidPose{nearest_rotation(sum_r), sum_t / std::max(1, n)};
  };
  RigidPose m = mean_of(std::vector<bool>(poses.size(), true));
  std::vector<double> dev(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i)
    dev[i] = angle_between(poses[i].rotation, m.rotation) +
             (poses[i].translation - m.translation).norm();  // rad + m: both small, comparable
  std::vector<double> sorted = dev;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2),
                   sorted.end());
  const double limit = 3 * sorted[sorted.size() / 2] + 1e-12;
  std::vector<bool> keep(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) keep[i] = dev[i] <= limit;
  return mean_of(keep);
}

ExtrinsicsResult calibrate_extrinsics(const std::vector<CameraViews>& cams,
                                      const ExtrinsicsOptions& options) {
  if (cams.size() < 2)
    throw ExtrinsicsError("a rig needs at least 2 cameras, got " + std::to_string(cams.size()));
  const std::vector<Instant> all = match(cams, options.max_stamp_gap_ns);
  const std::vector<int> shared = shared_counts(cams, all);
  require_overlap(cams, shared, options.min_shared_instants);
  std::vector<RigidPose> rig{RigidPose{}};
  for (std::size_t k = 1; k < cams.size(); ++k) rig.push_back(initial_camera(cams, all, k));
  const std::vector<Instant> used = spread(all, options.max_instants);
  detail::BaProblem problem = problem_of(cams, used, rig);
  const detail::BaReport ba = detail::bundle_adjust(problem, options.max_iterations);
  ExtrinsicsResult out;
  for (std::size_t k = 0; k < cams.size(); ++k)
    out.cameras.push_back({cams[k].id, {}, shared[k], 0, 0, 0});
  fill_statistics(problem, out);
  out.instants = static_cast<int>(used.size());
  out.iterations = ba.iterations;
  const double n = std::max<double>(1, 2.0 * static_cast<double>(problem.observations.size()));
  out.initial_rms_sigma = std::sqrt(ba.initial_cost / n);
  out.final_rms_sigma = std::sqrt(ba.final_cost / n);
  return out;
}

}  // namespace vg::calib
