#include "vg/ros2/ros_writer.hpp"

#include "vg/dds/error.hpp"

namespace vg::ros2 {
namespace {

dds_entity_t create_topic(const vg::dds::Participant& p, const dds_topic_descriptor_t* type,
                          const std::string& name) {
  return vg::dds::check(dds_create_topic(p.handle(), type, name.c_str(), nullptr, nullptr),
                        "dds_create_topic(" + name + ")");
}

}  // namespace

vg::dds::QosProfile ros_default_profile() noexcept {
  vg::dds::QosProfile q;
  q.reliability = vg::dds::QosProfile::Reliability::Reliable;
  q.durability = vg::dds::QosProfile::Durability::Volatile;
  q.history_depth = 10;
  q.liveliness_lease = std::nullopt;
  return q;
}

RosWriter::RosWriter(const vg::dds::Participant& participant, const dds_topic_descriptor_t* type,
                     std::string topic_name)
    : topic_(create_topic(participant, type, topic_name)),
      writer_(participant.handle(), topic_.get(), std::move(topic_name), ros_default_profile()) {}

}  // namespace vg::ros2
