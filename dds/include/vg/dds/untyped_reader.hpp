#pragma once
// The type-independent part of Reader<T>: creation with a QoS profile and events, loaned
// takes whose loans are returned on every path (also when a visitor throws), statuses.
#include <chrono>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>

#include <dds/dds.h>

#include "vg/dds/entity.hpp"
#include "vg/dds/qos.hpp"
#include "vg/dds/reader_events.hpp"
#include "vg/dds/status.hpp"

namespace vg::dds {

class UntypedReader {
 public:
  // Called once per valid sample (invalid ones, e.g. "no writers left" notices, are skipped).
  using Visitor = std::function<void(const void* sample, const dds_sample_info_t& info)>;
  // Called for every sample taken whose instance is no longer alive (DDS_IST_NOT_ALIVE_*: its
  // last writer lost liveliness or left, or disposed it), valid or not, after `Visitor` saw
  // it. Only the key fields of `sample` are meaningful.
  using GoneVisitor = std::function<void(const void* sample, const dds_sample_info_t& info)>;

  UntypedReader(dds_entity_t participant, dds_entity_t topic, std::string topic_name,
                const QosProfile& qos, ReaderEvents events);
  ~UntypedReader();
  UntypedReader(UntypedReader&&) noexcept;
  UntypedReader& operator=(UntypedReader&&) noexcept;

  // Takes everything the reader holds (or only `instance`); returns the valid samples seen.
  std::size_t take(const Visitor& visit, const GoneVisitor& gone = {});
  std::size_t take_instance(dds_instance_handle_t instance, const Visitor& visit);
  // DDS_HANDLE_NIL when the key of `key_sample` has never been seen.
  dds_instance_handle_t lookup_instance(const void* key_sample) const;

  // True as soon as the reader holds any sample; false after `timeout`.
  bool wait_for_data(std::chrono::nanoseconds timeout);

  // Calls `callback` on Cyclone's receive thread whenever data arrives (a DATA_AVAILABLE
  // listener): the lowest-latency way to react, with no thread switch. The callback may take
  // from this reader and write elsewhere; it must not throw (exceptions are swallowed) or
  // block. Set it once (std::logic_error otherwise); it stays until the reader is destroyed.
  void on_data_available(std::function<void()> callback);

  // Polled statuses; reading one resets its *_change counters.
  LivelinessChanged liveliness_changed() const;
  IncompatibleQos requested_incompatible_qos() const;
  MatchStatus subscription_matched() const;
  SampleRejected sample_rejected() const;

  dds_entity_t handle() const noexcept { return reader_.get(); }
  const std::string& topic_name() const noexcept { return topic_name_; }

 private:
  void delete_reader() noexcept;
  template <class TakeFn>
  std::size_t take_with(TakeFn take_fn, const Visitor& visit, const GoneVisitor& gone);
  std::string topic_name_;
  // Listener arguments: they outlive reader_.
  std::unique_ptr<ReaderEvents> events_;
  std::unique_ptr<std::function<void()>> on_data_;
  Entity reader_;
  Entity waitset_;  // wait_for_data: a waitset on a read condition of reader_
};

}  // namespace vg::dds
