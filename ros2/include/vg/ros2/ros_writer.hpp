#pragma once
// A writer of one ROS 2 topic: its own topic of a ROS 2 message type, with the QoS ROS 2's
// default profile has and rviz2 requests (reliable, volatile, keep last 10). Move-only.
#include <string>

#include <dds/dds.h>

#include "vg/dds/entity.hpp"
#include "vg/dds/participant.hpp"
#include "vg/dds/qos.hpp"
#include "vg/dds/untyped_writer.hpp"

namespace vg::ros2 {

// Reliable, volatile, keep last 10, no liveliness lease.
vg::dds::QosProfile ros_default_profile() noexcept;

class RosWriter {
 public:
  RosWriter(const vg::dds::Participant& participant, const dds_topic_descriptor_t* type,
            std::string topic_name);
  void write(const void* msg) { writer_.write(msg); }
  const std::string& topic_name() const noexcept { return writer_.topic_name(); }
  const vg::dds::UntypedWriter& writer() const noexcept { return writer_; }

 private:
  vg::dds::Entity topic_;
  vg::dds::UntypedWriter writer_;  // declared after topic_: deleted first
};

}  // namespace vg::ros2
