#include "vg/ros2/bridge.hpp"

#include "vg/ros2/convert.hpp"

namespace vg::ros2 {
namespace {

const dds_topic_descriptor_t* type_of(RosTopic topic) noexcept {
  switch (topic) {
    case RosTopic::Pose:
      return &geometry_msgs_msg_dds__PoseStamped__desc;
    case RosTopic::Trigger:
      return &std_msgs_msg_dds__Bool__desc;
    case RosTopic::Cursor:
      return &geometry_msgs_msg_dds__PointStamped__desc;
  }
  return &geometry_msgs_msg_dds__PoseStamped__desc;
}

std::optional<RosTopic> ros_topic_of(vg::dds::TopicKind kind) noexcept {
  using K = vg::dds::TopicKind;
  switch (kind) {
    case K::Pose6:
    case K::Pose4:
      return RosTopic::Pose;
    case K::Trigger:
      return RosTopic::Trigger;
    case K::Cursor:
      return RosTopic::Cursor;
    default:
      return std::nullopt;
  }
}

}  // namespace

Bridge::Bridge(const vg::dds::Participant& participant, BridgeOptions options,
               std::function<void(const std::string&)> log)
    : participant_(participant), options_(std::move(options)), log_(std::move(log)) {}

RosWriter* Bridge::writer(const std::string& device, RosTopic topic) {
  const auto key = std::make_pair(device, topic);
  if (auto it = writers_.find(key); it != writers_.end()) return &it->second;
  if (const auto why = device_token_error(device)) {
    ++counts_.refused_device_samples;
    if (refused_.insert(device).second) {
      log_("device '" + device + "' not bridged: " + *why);
    }
    return nullptr;
  }
  const dds_topic_descriptor_t* type = type_of(topic);
  auto [it, inserted] =
      writers_.try_emplace(key, participant_, type, dds_topic_name(device, topic));
  log_("publishing " + it->second.topic_name() + " (" + type->m_typename + ")");
  return &it->second;
}

void Bridge::handle(const record::Sample& sample) {
  std::visit(
      [&](const auto& s) {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, record::Pose6Sample> ||
                      std::is_same_v<S, record::Pose4Sample>) {
          pose(s);
        } else if constexpr (std::is_same_v<S, record::TriggerSample>) {
          trigger(s);
        } else if constexpr (std::is_same_v<S, record::CursorSample>) {
          cursor(s);
        }
      },
      sample);
}

ClockOffset Bridge::offset() const noexcept {
  return options_.stamps == StampClock::Realtime ? ClockOffset{} : ClockOffset::now();
}

void Bridge::pose(const record::Pose6Sample& s) { publish_pose(s); }

void Bridge::pose(const record::Pose4Sample& s) { publish_pose(s); }

template <class PoseSample>
void Bridge::publish_pose(const PoseSample& s) {
  auto msg = to_pose_stamped(s, options_.frame_id, offset());
  if (!msg) {
    ++counts_.lost_not_published;
    return;
  }
  if (RosWriter* w = writer(s.header.device, RosTopic::Pose)) {
    w->write(&msg->get());
    ++counts_.poses;
  }
}

void Bridge::trigger(const record::TriggerSample& s) {
  const auto msg = to_bool(s);
  if (RosWriter* w = writer(s.header.device, RosTopic::Trigger)) {
    w->write(&msg);
    ++counts_.triggers;
  }
}

void Bridge::cursor(const record::CursorSample& s) {
  auto msg = to_point_stamped(s, options_.cursor_frame_id, offset());
  if (!msg) {
    ++counts_.lost_not_published;
    return;
  }
  if (RosWriter* w = writer(s.header.device, RosTopic::Cursor)) {
    w->write(&msg->get());
    ++counts_.cursors;
  }
}

void Bridge::device_gone(vg::dds::TopicKind topic, const std::string& device) {
  const auto ros = ros_topic_of(topic);
  if (!ros) return;
  if (auto it = writers_.find({device, *ros}); it != writers_.end()) {
    log_("device '" + device + "' gone: deleted " + it->second.topic_name());
    writers_.erase(it);
  }
}

}  // namespace vg::ros2
