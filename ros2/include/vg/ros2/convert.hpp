#pragma once
// vg::record samples as ROS 2 messages (idl/ros2/, the shapes ROS 2 defines). The pose code
// knows nothing of this; only the bridge uses it.
//   pose6   -> geometry_msgs/PoseStamped: position, quaternion reordered from w x y z to
//              x y z w
//   pose4   -> geometry_msgs/PoseStamped: position, the roll as a rotation about the camera's
//              z axis
//   trigger -> std_msgs/Bool: pressed
//   cursor  -> geometry_msgs/PointStamped: screen pixels (x right, y down), z = 0
// A lost pose or an invisible cursor gives nullopt: nothing is published for it.
// header.stamp is the capture time on CLOCK_REALTIME (ROS time): capture_ns is CLOCK_MONOTONIC,
// moved by the offset between the two clocks.
#include <cstdint>
#include <optional>
#include <string>

#include "geometry_msgs/msg/PointStamped.h"
#include "geometry_msgs/msg/PoseStamped.h"
#include "std_msgs/msg/Bool.h"
#include "vg/record/samples.hpp"

namespace vg::ros2 {

// CLOCK_REALTIME - CLOCK_MONOTONIC in nanoseconds.
struct ClockOffset {
  std::int64_t realtime_minus_monotonic_ns{0};
  // Read from both clocks now.
  static ClockOffset now() noexcept;
};

// ROS 2's builtin_interfaces/Time of a CLOCK_REALTIME stamp: sec = floor(ns / 1e9) (int32,
// as ROS 2 defines it), nanosec = the rest (0 .. 999999999).
builtin_interfaces_msg_dds__Time_ ros_time(std::int64_t realtime_ns) noexcept;

// A message and the storage its frame id points into (the IDL string is a char*).
template <class M>
struct Stamped {
  M msg{};
  std::string frame_id;
  // The message with header.frame_id pointing at frame_id; valid while this object lives.
  const M& get() {
    msg.header.frame_id = frame_id.data();
    return msg;
  }
};

std::optional<Stamped<geometry_msgs_msg_dds__PoseStamped_>> to_pose_stamped(
    const record::Pose6Sample& s, const std::string& frame_id, ClockOffset clock);
std::optional<Stamped<geometry_msgs_msg_dds__PoseStamped_>> to_pose_stamped(
    const record::Pose4Sample& s, const std::string& frame_id, ClockOffset clock);
std::optional<Stamped<geometry_msgs_msg_dds__PointStamped_>> to_point_stamped(
    const record::CursorSample& s, const std::string& frame_id, ClockOffset clock);
std_msgs_msg_dds__Bool_ to_bool(const record::TriggerSample& s) noexcept;

}  // namespace vg::ros2
