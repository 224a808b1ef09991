#pragma once
// A typed DDS reader. It owns its topic and takes its QoS from reader_profile_for(kind) unless
// told otherwise. Move-only. Samples are copied out of loans, which are always returned.
#include <algorithm>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "vg/dds/participant.hpp"
#include "vg/dds/topic.hpp"
#include "vg/dds/untyped_reader.hpp"

namespace vg::dds {

template <WireType T>
class Reader {
 public:
  static constexpr TopicKind kind = TopicTraits<T>::kind;

  explicit Reader(const Participant& participant, std::optional<QosProfile> qos = std::nullopt,
                  ReaderEvents events = {})
      : Reader(participant, topic_name(TopicTraits<T>::kind), std::move(qos), std::move(events)) {}
  // On a topic of this type with another name (e.g. an echo topic of a benchmark).
  Reader(const Participant& participant, std::string_view topic,
         std::optional<QosProfile> qos = std::nullopt, ReaderEvents events = {})
      : topic_(participant, topic),
        reader_(participant.handle(), topic_.handle(), topic_.name(),
                qos.value_or(reader_profile_for(TopicTraits<T>::kind)), std::move(events)) {}

  // Every sample held, all keys, oldest first per key.
  std::vector<T> take_all() {
    std::vector<T> out;
    reader_.take(
        [&](const void* s, const dds_sample_info_t&) { out.push_back(*static_cast<const T*>(s)); });
    return out;
  }

  // take_all(), and the device ids of the instances that have no live writer any more (their
  // last writer's lease expired, or it left or disposed them): the samples come first.
  std::vector<T> take_all(std::vector<std::string>& gone_devices) {
    std::vector<T> out;
    reader_.take(
        [&](const void* s, const dds_sample_info_t&) { out.push_back(*static_cast<const T*>(s)); },
        [&](const void* s, const dds_sample_info_t&) {
          const auto& id = static_cast<const T*>(s)->device_id;
          gone_devices.emplace_back(id, strnlen(id, sizeof id));
        });
    // One entry per device (a device may have several samples taken): sorted, so that a
    // writer leaving with thousands of instances costs n log n, not n squared.
    std::sort(gone_devices.begin(), gone_devices.end());
    gone_devices.erase(std::unique(gone_devices.begin(), gone_devices.end()), gone_devices.end());
    return out;
  }

  // The newest sample (by source timestamp) over all keys; everything held is taken.
  std::optional<T> take_latest() {
    std::optional<T> newest;
    dds_time_t newest_ts = 0;
    reader_.take([&](const void* s, const dds_sample_info_t& info) {
      if (!newest || info.source_timestamp >= newest_ts) {
        newest = *static_cast<const T*>(s);
        newest_ts = info.source_timestamp;
      }
    });
    return newest;
  }

  // The newest sample of one device (key); the other keys' samples stay in the reader. Not for
  // a type keyed by more than the device (vg_msg_Observation6: device and camera).
  std::optional<T> take_latest(std::string_view device_id) requires(!requires(T t) {
    t.camera_id[0];
  }) {
    T key{};
    const std::size_t n = std::min(device_id.size(), sizeof(key.device_id) - 1);
    std::memcpy(key.device_id, device_id.data(), n);
    const dds_instance_handle_t instance = reader_.lookup_instance(&key);
    if (instance == DDS_HANDLE_NIL) return std::nullopt;
    std::optional<T> newest;
    dds_time_t newest_ts = 0;
    reader_.take_instance(instance, [&](const void* s, const dds_sample_info_t& info) {
      if (!newest || info.source_timestamp >= newest_ts) {
        newest = *static_cast<const T*>(s);
        newest_ts = info.source_timestamp;
      }
    });
    return newest;
  }

  bool wait_for_data(std::chrono::nanoseconds timeout) { return reader_.wait_for_data(timeout); }
  // See UntypedReader::on_data_available: called on Cyclone's receive thread.
  void on_data_available(std::function<void()> callback) {
    reader_.on_data_available(std::move(callback));
  }
  LivelinessChanged liveliness_changed() const { return reader_.liveliness_changed(); }
  IncompatibleQos requested_incompatible_qos() const {
    return reader_.requested_incompatible_qos();
  }
  MatchStatus subscription_matched() const { return reader_.subscription_matched(); }
  SampleRejected sample_rejected() const { return reader_.sample_rejected(); }
  dds_entity_t handle() const noexcept { return reader_.handle(); }

 private:
  Topic<T> topic_;
  UntypedReader reader_;  // declared after topic_: deleted first
};

}  // namespace vg::dds
