#include "vg/vtk/vgTrackerInputSource.h"

#include <exception>
#include <string>

#include <vtkObjectFactory.h>

#include "vg/input/input_queue.hpp"
#include "vg/input/tracker_listener.hpp"
#include "vg/record/jsonl_codec.hpp"

vtkStandardNewMacro(vgTrackerInputSource)

struct vgTrackerInputSource::Internals {
  vg::input::InputQueue queue;
  vg::input::TrackerListener listener{queue};
};

vgTrackerInputSource::vgTrackerInputSource() : Internal(std::make_unique<Internals>()) {}

vgTrackerInputSource::~vgTrackerInputSource() { this->Stop(); }

bool vgTrackerInputSource::Start(int domain) {
  try {
    this->Internal->listener.start(domain);
  } catch (const std::exception& e) {
    this->LastError = std::string("DDS subscription failed: ") + e.what();
    return false;
  }
  return true;
}

void vgTrackerInputSource::Stop() { this->Internal->listener.stop(); }

bool vgTrackerInputSource::IsRunning() const { return this->Internal->listener.running(); }

void vgTrackerInputSource::SetLimits(const vg::input::Limits& limits) {
  this->Internal->queue.set_filter(vg::input::SampleFilter(limits));
}

void vgTrackerInputSource::Push(const vg::record::Sample& sample) {
  this->Internal->queue.push(sample);
}

bool vgTrackerInputSource::PushJsonLine(const char* line) {
  if (!line) {
    this->LastError = "PushJsonLine: null line";
    return false;
  }
  try {
    this->Push(vg::record::from_jsonl(line));
  } catch (const std::exception& e) {
    this->LastError = std::string("PushJsonLine: not a sample line: ") + e.what();
    return false;
  }
  return true;
}

void vgTrackerInputSource::PushRead(const vg::record::Sample& sample) {
  this->Internal->queue.push_read(sample);
}

std::vector<vg::record::Sample> vgTrackerInputSource::Drain() {
  return this->Internal->queue.drain();
}

std::vector<std::string> vgTrackerInputSource::TakeGoneDevices() {
  return this->Internal->queue.take_gone();
}

void vgTrackerInputSource::MarkGone(const std::string& device) {
  this->Internal->queue.mark_gone(device);
}

vgTrackerInputStats vgTrackerInputSource::GetStats() const {
  const auto c = this->Internal->queue.counters();
  vgTrackerInputStats s;
  const std::uint64_t rejected = this->Internal->listener.rejected();
  s.received = c.received + rejected;
  s.accepted = c.accepted;
  s.dropped = c.dropped + rejected;
  s.coalesced = c.coalesced;
  s.edges_overflowed = c.edges_overflowed;
  s.devices_gone = c.devices_gone;
  s.last_drop_reason = c.last_drop_reason;
  if (rejected > 0 && s.last_drop_reason.empty()) s.last_drop_reason = "rejected by the DDS layer";
  s.qos_problem = this->Internal->listener.qos_problem();
  s.over_device_limit = this->Internal->listener.over_device_limit();
  return s;
}

vtkTypeUInt64 vgTrackerInputSource::GetReceivedCount() const { return this->GetStats().received; }
vtkTypeUInt64 vgTrackerInputSource::GetAcceptedCount() const { return this->GetStats().accepted; }
vtkTypeUInt64 vgTrackerInputSource::GetDroppedCount() const { return this->GetStats().dropped; }
vtkTypeUInt64 vgTrackerInputSource::GetDevicesGoneCount() const {
  return this->GetStats().devices_gone;
}

vtkTypeUInt64 vgTrackerInputSource::GetSeenCount() const {
  return this->Internal->queue.counters().received + this->Internal->listener.rejected();
}

void vgTrackerInputSource::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  const auto s = this->GetStats();
  os << indent << "Running: " << this->IsRunning() << "\n";
  os << indent << "Received: " << s.received << " accepted: " << s.accepted
     << " dropped: " << s.dropped << " coalesced: " << s.coalesced << "\n";
}
