#pragma once
// The DDS listener of the plugin: a thread subscribed to the Vision Graph topics that puts
// every sample into the input queue (latest value per topic and device, trigger edges kept),
// which the render thread drains, and notes each device whose tracker went away (its DDS
// writers' lease expired, or they left). Samples can also be pushed directly (replay without
// DDS). Internal to the plugin and its tools: it exposes vg::record types.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <vtkObject.h>
#include <vtkWrappingHints.h>

#include "vg/record/samples.hpp"

#ifndef __VTK_WRAP__  // VTK 9.1's wrapper parser does not read C++17 nested namespaces
namespace vg::input {
struct Limits;
}
#endif

struct vgTrackerInputStats {
  std::uint64_t received{0};  // samples that reached the plugin (DDS and pushed)
  std::uint64_t accepted{0};
  std::uint64_t dropped{0};    // rejected by the plugin's filter or by the DDS layer
  std::uint64_t coalesced{0};  // replaced by a newer sample before the render thread ran
  std::uint64_t edges_overflowed{0};
  std::uint64_t devices_gone{0};  // "tracker gone" notices, per device (DDS instance state)
  std::string last_drop_reason;
  std::string qos_problem;  // the newest incompatible QoS of the DDS readers, if any
  // Samples of new device ids DDS refused: a reader already held vg::dds::kMaxReaderInstances.
  std::uint64_t over_device_limit{0};
};

class vgTrackerInputSource : public vtkObject {
 public:
  static vgTrackerInputSource* New();
  vtkTypeMacro(vgTrackerInputSource, vtkObject)
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // Joins DDS domain `domain` (configuration from CYCLONEDDS_URI) and starts the listener
  // thread. Returns false and sets GetLastError() when DDS cannot be set up.
  bool Start(int domain);
  void Stop();
  bool IsRunning() const;
  const std::string& GetLastError() const { return this->LastError; }

  void SetLimits(const vg::input::Limits& limits);
  // Any thread: as if the sample had arrived over DDS (the record contract is checked here).
  void Push(const vg::record::Sample& sample);
  // Push of the sample one line of the JSONL record format holds (docs/dds.md; the
  // plain-argument push of the Python module). Returns false, sets GetLastError() and pushes
  // nothing when the line is not a sample or breaks the record contract. (GetLastError is
  // shared: one thread at a time.)
  bool PushJsonLine(const char* line);
  // Any thread: a sample the JSONL reader has validated (a replayed record).
  void PushRead(const vg::record::Sample& sample);
  // Render thread: everything new since the last call, in frame order.
  std::vector<vg::record::Sample> Drain();
  // Render thread, after Drain(): the devices whose tracker went away since the last call
  // and has not come back (a pose or cursor of the device would have cleared it).
  std::vector<std::string> TakeGoneDevices();
  // Any thread: as if DDS had reported the tracker of `device` gone.
  void MarkGone(const std::string& device);

  // (A struct: not in the Python module, which has the counters below.)
  VTK_WRAPEXCLUDE vgTrackerInputStats GetStats() const;
  // GetStats' counters one by one.
  vtkTypeUInt64 GetReceivedCount() const;
  vtkTypeUInt64 GetAcceptedCount() const;
  vtkTypeUInt64 GetDroppedCount() const;
  vtkTypeUInt64 GetDevicesGoneCount() const;
  // Samples the listener has seen (accepted, dropped by the filter, or rejected by DDS).
  vtkTypeUInt64 GetSeenCount() const;

 protected:
  vgTrackerInputSource();
  ~vgTrackerInputSource() override;

 private:
  vgTrackerInputSource(const vgTrackerInputSource&) = delete;
  void operator=(const vgTrackerInputSource&) = delete;
  struct Internals;
  std::unique_ptr<Internals> Internal;
  std::string LastError;
};
