#include "vg/ros2/convert.hpp"

#include <time.h>

#include <climits>
#include <cmath>

namespace vg::ros2 {
namespace {

std::int64_t clock_ns(clockid_t id) noexcept {
  timespec ts{};
  clock_gettime(id, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

template <class M>
Stamped<M> stamped(const record::SampleHeader& h, const std::string& frame_id, ClockOffset clock) {
  Stamped<M> out;
  out.frame_id = frame_id;
  out.msg.header.stamp = ros_time(h.capture_ns + clock.realtime_minus_monotonic_ns);
  return out;
}

}  // namespace

ClockOffset ClockOffset::now() noexcept {
  // A monotonic read on both sides of the realtime read, the offset taken at their midpoint;
  // of three tries the narrowest (a thread preempted between the reads widens its window).
  std::int64_t best_window = INT64_MAX, offset = 0;
  for (int i = 0; i < 3; ++i) {
    const std::int64_t m0 = clock_ns(CLOCK_MONOTONIC);
    const std::int64_t r = clock_ns(CLOCK_REALTIME);
    const std::int64_t m1 = clock_ns(CLOCK_MONOTONIC);
    if (m1 - m0 < best_window) {
      best_window = m1 - m0;
      offset = r - (m0 + (m1 - m0) / 2);
    }
  }
  return {offset};
}

builtin_interfaces_msg_dds__Time_ ros_time(std::int64_t realtime_ns) noexcept {
  std::int64_t sec = realtime_ns / 1000000000LL;
  std::int64_t nsec = realtime_ns % 1000000000LL;
  if (nsec < 0) {
    nsec += 1000000000LL;
    sec -= 1;
  }
  builtin_interfaces_msg_dds__Time_ t{};
  t.sec = static_cast<std::int32_t>(sec);
  t.nanosec = static_cast<std::uint32_t>(nsec);
  return t;
}

std::optional<Stamped<geometry_msgs_msg_dds__PoseStamped_>> to_pose_stamped(
    const record::Pose6Sample& s, const std::string& frame_id, ClockOffset clock) {
  if (s.state != TrackingState::Tracking || !s.position_m || !s.quaternion_wxyz) {
    return std::nullopt;
  }
  auto out = stamped<geometry_msgs_msg_dds__PoseStamped_>(s.header, frame_id, clock);
  const auto& p = *s.position_m;
  const auto& q = *s.quaternion_wxyz;
  out.msg.pose.position = {p[0], p[1], p[2]};
  out.msg.pose.orientation = {q[1], q[2], q[3], q[0]};
  return out;
}

std::optional<Stamped<geometry_msgs_msg_dds__PoseStamped_>> to_pose_stamped(
    const record::Pose4Sample& s, const std::string& frame_id, ClockOffset clock) {
  if (s.state != TrackingState::Tracking || !s.position_m || !s.roll_deg) return std::nullopt;
  auto out = stamped<geometry_msgs_msg_dds__PoseStamped_>(s.header, frame_id, clock);
  const auto& p = *s.position_m;
  const double half = *s.roll_deg * M_PI / 360.0;
  out.msg.pose.position = {p[0], p[1], p[2]};
  out.msg.pose.orientation = {0.0, 0.0, std::sin(half), std::cos(half)};
  return out;
}

std::optional<Stamped<geometry_msgs_msg_dds__PointStamped_>> to_point_stamped(
    const record::CursorSample& s, const std::string& frame_id, ClockOffset clock) {
  if (!s.visible || !s.screen_px) return std::nullopt;
  auto out = stamped<geometry_msgs_msg_dds__PointStamped_>(s.header, frame_id, clock);
  out.msg.point = {(*s.screen_px)[0], (*s.screen_px)[1], 0.0};
  return out;
}

std_msgs_msg_dds__Bool_ to_bool(const record::TriggerSample& s) noexcept {
  std_msgs_msg_dds__Bool_ b{};
  b.data = s.pressed;
  return b;
}

}  // namespace vg::ros2
