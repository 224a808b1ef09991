#include "vg/fusion/fuser.hpp"

#include <algorithm>
#include <stdexcept>

#include <Eigen/Geometry>

namespace vg::fusion {
namespace {

RigidPose compose(const RigidPose& a, const RigidPose& b) {
  return {a.rotation * b.rotation, a.rotation * b.translation + a.translation};
}

// The device `dt` seconds later at constant velocity.
RigidPose advance(const RigidPose& p, const Eigen::Vector3d& linear, const Eigen::Vector3d& angular,
                  double dt) {
  return {camera::exp_so3(angular * dt) * p.rotation, p.translation + linear * dt};
}

// The pose the camera must have for an observation made `dt` seconds before the device reached
// `device_at_t`: with the device's motion undone, x(c) = E x(t) + (I - E) T - v dt,
// E = exp(-w dt), the camera sees p = Rc^T (x(c) - tc) = (E^T Rc)^T (x(t) - E^T (tc - c)).
RigidPose shifted_camera(const RigidPose& cam, const RigidPose& device_at_t,
                         const Eigen::Vector3d& linear, const Eigen::Vector3d& angular, double dt) {
  const Eigen::Matrix3d e = camera::exp_so3(-angular * dt);
  const Eigen::Vector3d c =
      (Eigen::Matrix3d::Identity() - e) * device_at_t.translation - linear * dt;
  return {e.transpose() * cam.rotation, e.transpose() * (cam.translation - c)};
}

}  // namespace

Fuser::Fuser(std::vector<RigCamera> rig, FuserOptions options)
    : rig_(std::move(rig)), options_(options), latest_(rig_.size()) {
  if (rig_.empty()) throw std::invalid_argument("a rig needs at least one camera");
  for (std::size_t i = 0; i < rig_.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (rig_[i].id == rig_[j].id)
        throw std::invalid_argument("camera '" + rig_[i].id + "' is in the rig twice");
}

int Fuser::camera_index(const std::string& id) const {
  for (std::size_t i = 0; i < rig_.size(); ++i)
    if (rig_[i].id == id) return static_cast<int>(i);
  return -1;
}

AddStatus Fuser::add(const Observation& o, FusedPose& out) {
  const int k = camera_index(o.camera);
  if (k < 0) return AddStatus::UnknownCamera;
  auto& slot = latest_[static_cast<std::size_t>(k)];
  if (slot && o.capture_ns <= slot->capture_ns) return AddStatus::OutOfOrder;
  slot = o;
  std::int64_t t = o.capture_ns;
  for (const auto& l : latest_)
    if (l) t = std::max(t, l->capture_ns);
  out = fuse(t);
  return AddStatus::Fused;
}

// A least-squares line through the history's poses against time (translations, and rotations
// as rotation vectors relative to the newest): its slope is the velocity.
std::optional<Fuser::Motion> Fuser::velocity(std::int64_t t) const {
  if (history_.size() < 2) return std::nullopt;
  const Stamped& newest = history_.back();
  if (t - newest.t > options_.velocity_window_ns ||
      newest.t - history_.front().t > options_.velocity_window_ns)
    return std::nullopt;
  double st = 0, stt = 0;
  Eigen::Vector3d sp = Eigen::Vector3d::Zero(), stp = Eigen::Vector3d::Zero();
  Eigen::Vector3d sr = Eigen::Vector3d::Zero(), str = Eigen::Vector3d::Zero();
  for (const auto& h : history_) {
    const double x = static_cast<double>(h.t - newest.t) * 1e-9;
    const Eigen::AngleAxisd turn(h.pose.rotation * newest.pose.rotation.transpose());
    const Eigen::Vector3d r = turn.axis() * turn.angle();
    st += x;
    stt += x * x;
    sp += h.pose.translation;
    stp += x * h.pose.translation;
    sr += r;
    str += x * r;
  }
  const double n = static_cast<double>(history_.size());
  const double den = n * stt - st * st;
  if (!(den > 0)) return std::nullopt;
  return Motion{(n * stp - st * sp) / den, (n * str - st * sr) / den};
}

FusedPose Fuser::fuse(std::int64_t t) {
  FusedPose out;
  out.capture_ns = t;
  std::vector<std::size_t> used;
  for (std::size_t k = 0; k < latest_.size(); ++k) {
    const auto& l = latest_[k];
    if (!l) continue;
    if (l->capture_ns == t) out.frame = l->frame;
    if (usable(*l) && t - l->capture_ns <= options_.match_window_ns) used.push_back(k);
  }
  if (used.empty()) {
    cameras_.clear();
    return out;
  }
  const auto motion = velocity(t);
  const Eigen::Vector3d v = motion ? motion->linear : Eigen::Vector3d::Zero();
  const Eigen::Vector3d w = motion ? motion->angular : Eigen::Vector3d::Zero();
  // The best single view: the most points, then the newest.
  const std::size_t best = *std::max_element(used.begin(), used.end(), [&](auto a, auto b) {
    const auto& x = *latest_[a];
    const auto& y = *latest_[b];
    if (x.points.size() != y.points.size()) return x.points.size() < y.points.size();
    return x.capture_ns < y.capture_ns;
  });
  const Observation& b = *latest_[best];
  const RigidPose initial = advance(compose(rig_[best].world_from_camera, *b.camera_from_device), v,
                                    w, static_cast<double>(t - b.capture_ns) * 1e-9);
  std::vector<View> views;
  std::vector<CameraView> named;
  for (std::size_t k : used) {
    const Observation& l = *latest_[k];
    const std::int64_t shift = t - l.capture_ns;
    views.push_back({shifted_camera(rig_[k].world_from_camera, initial, v, w,
                                    static_cast<double>(shift) * 1e-9),
                     l.points});
    named.push_back({rig_[k].id, views.back()});
    out.max_shift_ns = std::max(out.max_shift_ns, shift);
  }
  const SolveResult s = solve_device_pose(views, initial, options_.solve);
  if (!s.ok) {
    cameras_.clear();
    return out;
  }
  out.tracking = true;
  for (std::size_t k : used) out.cameras.push_back(rig_[k].id);
  hand_over(t, named, s.world_from_device);
  out.world_from_device = faded(t, s.world_from_device);
  last_views_ = std::move(named);
  last_output_ = out.world_from_device;
  out.handover_m = (out.world_from_device.translation - s.world_from_device.translation).norm();
  out.points = s.points;
  out.rms_sigma = s.rms_sigma;
  out.predicted = motion.has_value() && out.max_shift_ns > 0;
  if (!history_.empty() && history_.back().t == t) history_.pop_back();
  history_.push_back({t, out.world_from_device});
  if (history_.size() > kHistory) history_.erase(history_.begin());
  return out;
}

namespace {

bool contains(const std::vector<std::string>& ids, const std::string& id) {
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}

// The views of `views` whose camera is in `ids`.
template <class Named>
std::vector<View> views_of(const std::vector<Named>& views, const std::vector<std::string>& ids) {
  std::vector<View> out;
  for (const auto& v : views)
    if (contains(ids, v.id)) out.push_back(v.view);
  return out;
}

}  // namespace

// A change of the contributing cameras starts a new fade of `target` - `from` (positions at one
// instant).
void Fuser::hand_over(std::int64_t t, const std::vector<CameraView>& views,
                      const RigidPose& solved) {
  std::vector<std::string> ids;
  for (const auto& v : views) ids.push_back(v.id);
  if (ids == cameras_) return;
  const auto all_in = [](const std::vector<std::string>& a, const std::vector<std::string>& b) {
    return std::all_of(a.begin(), a.end(), [&](const auto& id) { return contains(b, id); });
  };
  std::optional<RigidPose> target, from;
  if (!cameras_.empty() && options_.handover_ns > 0) {
    if (all_in(cameras_, ids)) {  // joined: the old cameras' pose now, as it was being faded
      const SolveResult old = solve_device_pose(views_of(views, cameras_), solved, options_.solve);
      if (old.ok) target = faded(t, old.world_from_device), from = solved;
    } else if (all_in(ids, cameras_)) {  // left: the last pose against the rest's, then
      const SolveResult rest =
          solve_device_pose(views_of(last_views_, ids), last_output_, options_.solve);
      if (rest.ok) target = last_output_, from = rest.world_from_device;
    }
  }
  cameras_ = std::move(ids);
  handover_start_ = t;
  handover_t_.setZero();
  if (target) handover_t_ = target->translation - from->translation;
}

RigidPose Fuser::faded(std::int64_t t, const RigidPose& solved) const {
  if (options_.handover_ns <= 0) return solved;
  const double f =
      1.0 - static_cast<double>(t - handover_start_) / static_cast<double>(options_.handover_ns);
  if (!(f > 0)) return solved;
  return {solved.rotation, solved.translation + f * handover_t_};
}

}  // namespace vg::fusion
