#pragma once
// Republishes Vision Graph samples as ROS 2 messages: per device, rt/vg/<device>/pose
// (geometry_msgs/PoseStamped, from pose6 and pose4), rt/vg/<device>/trigger (std_msgs/Bool, one
// per edge) and rt/vg/<device>/cursor (geometry_msgs/PointStamped). A device's writers are
// created with its first sample and deleted when the device is gone (its tracker's writer
// left or its lease ran out), so ROS 2 readers see the tracker vanish too.
#include <cstdint>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <utility>

#include "vg/core/clock.hpp"
#include "vg/dds/participant.hpp"
#include "vg/dds/qos.hpp"
#include "vg/record/samples.hpp"
#include "vg/ros2/convert.hpp"
#include "vg/ros2/names.hpp"
#include "vg/ros2/ros_writer.hpp"

namespace vg::ros2 {

struct BridgeOptions {
  std::string frame_id{"vg_camera"};         // poses: the camera frame
  std::string cursor_frame_id{"vg_screen"};  // cursor: screen pixels
  // The trackers' --clock: monotonic stamps are moved onto CLOCK_REALTIME (ROS time) by this
  // machine's offset between the clocks; realtime stamps are ROS time already.
  StampClock stamps{StampClock::Monotonic};
};

struct BridgeCounts {
  std::uint64_t poses{0}, triggers{0}, cursors{0};
  std::uint64_t lost_not_published{0};      // poses not tracking, cursors not visible
  std::uint64_t refused_device_samples{0};  // device id not a ROS 2 name token
};

class Bridge {
 public:
  // `log` gets one line per event worth telling (a topic created or deleted, a device refused).
  Bridge(const vg::dds::Participant& participant, BridgeOptions options,
         std::function<void(const std::string&)> log);

  // Converts one sample and writes it (status and screen samples are not bridged).
  void handle(const record::Sample& sample);
  // The device's writer on that vg topic is gone: delete the ROS 2 writer it fed.
  void device_gone(vg::dds::TopicKind topic, const std::string& device);

  const BridgeCounts& counts() const noexcept { return counts_; }

 private:
  RosWriter* writer(const std::string& device, RosTopic topic);
  ClockOffset offset() const noexcept;  // from the samples' stamps to ROS time
  void pose(const record::Pose6Sample& s);
  void pose(const record::Pose4Sample& s);
  template <class PoseSample>
  void publish_pose(const PoseSample& s);
  void trigger(const record::TriggerSample& s);
  void cursor(const record::CursorSample& s);

  const vg::dds::Participant& participant_;
  BridgeOptions options_;
  std::function<void(const std::string&)> log_;
  std::map<std::pair<std::string, RosTopic>, RosWriter> writers_;
  std::set<std::string> refused_;
  BridgeCounts counts_;
};

}  // namespace vg::ros2
