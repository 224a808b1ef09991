#include "vg/ros2/names.hpp"

namespace vg::ros2 {
namespace {

bool is_alpha(char c) noexcept { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool is_digit(char c) noexcept { return c >= '0' && c <= '9'; }

}  // namespace

std::string_view suffix(RosTopic topic) noexcept {
  switch (topic) {
    case RosTopic::Pose:
      return "pose";
    case RosTopic::Trigger:
      return "trigger";
    case RosTopic::Cursor:
      return "cursor";
  }
  return "pose";
}

std::optional<std::string> device_token_error(std::string_view device) {
  if (device.empty()) return "empty device id";
  if (is_digit(device.front())) return "a ROS 2 name token must not start with a digit";
  for (char c : device) {
    if (!is_alpha(c) && !is_digit(c) && c != '_') {
      return "a ROS 2 name token holds only letters, digits and '_'";
    }
  }
  return std::nullopt;
}

std::optional<std::string> frame_id_error(std::string_view frame_id) {
  if (frame_id.empty()) return "empty frame id";
  if (frame_id.size() > 255) return "longer than 255 characters";
  if (frame_id.front() == '/') return "a leading '/' (tf2 refuses it)";
  for (char c : frame_id) {
    if (!is_alpha(c) && !is_digit(c) && c != '_' && c != '-' && c != '.' && c != '/') {
      return "only letters, digits, '_', '-', '.' and '/' are allowed";
    }
  }
  return std::nullopt;
}

std::string dds_topic_name(std::string_view device, RosTopic topic) {
  std::string name = "rt/vg/";
  name += device;
  name += '/';
  name += suffix(topic);
  return name;
}

}  // namespace vg::ros2
