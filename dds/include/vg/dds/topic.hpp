#pragma once
// A typed topic on a participant; name and type come from TopicTraits<T>.
#include <string>
#include <string_view>

#include "vg/dds/entity.hpp"
#include "vg/dds/error.hpp"
#include "vg/dds/participant.hpp"
#include "vg/dds/topic_traits.hpp"

namespace vg::dds {

template <WireType T>
class Topic {
 public:
  explicit Topic(const Participant& participant,
                 std::string_view name = topic_name(TopicTraits<T>::kind))
      : name_(name),
        topic_(check(dds_create_topic(participant.handle(), TopicTraits<T>::descriptor(),
                                      name_.c_str(), nullptr, nullptr),
                     "dds_create_topic(" + name_ + ")")) {}

  dds_entity_t handle() const noexcept { return topic_.get(); }
  const std::string& name() const noexcept { return name_; }

 private:
  std::string name_;
  Entity topic_;
};

}  // namespace vg::dds
