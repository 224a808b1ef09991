#pragma once
// ROS 2 names of the bridged topics: the DDS topic of a ROS 2 topic is "rt" + its name
// (ROS 2's middleware convention), so /vg/<device>/pose is the DDS topic rt/vg/<device>/pose.
#include <optional>
#include <string>
#include <string_view>

namespace vg::ros2 {

// What a topic of one device carries.
enum class RosTopic { Pose, Trigger, Cursor };

// "pose", "trigger", "cursor".
std::string_view suffix(RosTopic topic) noexcept;

// Why a device id cannot be a token of a ROS 2 topic name (letters, digits and '_', not
// starting with a digit), or nullopt when it can.
std::optional<std::string> device_token_error(std::string_view device);

// Why a string cannot be a frame id (empty, longer than 255 characters, a leading '/' (tf2
// refuses it), a character outside letters, digits, '_', '-', '.', '/'), or nullopt.
std::optional<std::string> frame_id_error(std::string_view frame_id);

// "rt/vg/<device>/<suffix>"; the device must pass device_token_error().
std::string dds_topic_name(std::string_view device, RosTopic topic);

}  // namespace vg::ros2
