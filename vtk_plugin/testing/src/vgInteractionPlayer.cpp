#include "vg/vtk/vgInteractionPlayer.h"

#include <chrono>
#include <cmath>
#include <exception>
#include <optional>
#include <set>
#include <thread>
#include <variant>
#include <vector>

#include <vtkObjectFactory.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkSmartPointer.h>

#include "vg/dds/participant.hpp"
#include "vg/dds/qos.hpp"
#include "vg/dds/sample_publisher.hpp"
#include "vg/record/jsonl_codec.hpp"
#include "vg/record/jsonl_reader.hpp"
#include "vg/record/validate.hpp"
#include "vg/vtk/vgInteractorStyleTracker.h"
#include "vg/vtk/vgTrackerInputSource.h"

vtkStandardNewMacro(vgInteractionPlayer);

namespace {

using Clock = std::chrono::steady_clock;

struct Wait {
  double seconds{0};
};
using Step = std::variant<vg::record::Sample, Wait>;

std::int64_t StampOf(const vg::record::Sample& s) {
  return std::visit([](const auto& x) { return x.header.capture_ns; }, s);
}

vg::dds::TopicKind KindOf(const vg::record::Sample& s) {
  return static_cast<vg::dds::TopicKind>(s.index());  // record::Sample's order is TopicKind's
}

}  // namespace

struct vgInteractionPlayer::Internals {
  vtkSmartPointer<vgInteractorStyleTracker> tracker;
  std::vector<Step> steps;
  // The replay clock the tracker reads (shared with its clock function, which may outlive
  // this object inside a tracker the application keeps).
  std::shared_ptr<Clock::time_point> now{std::make_shared<Clock::time_point>(Clock::now())};
  Clock::time_point start{*now};
  std::optional<std::int64_t> lastStampNs;
  std::optional<vg::dds::Participant> participant;
  std::optional<vg::dds::SamplePublisher> publisher;
  std::set<vg::dds::TopicKind> matched;

  void Advance(std::int64_t stampNs) {
    if (lastStampNs && stampNs > *lastStampNs)
      *now += std::chrono::nanoseconds(stampNs - *lastStampNs);
    lastStampNs = stampNs;
  }
};

vgInteractionPlayer::vgInteractionPlayer() : Internal(std::make_unique<Internals>()) {}

vgInteractionPlayer::~vgInteractionPlayer() {
  if (this->Internal->tracker) this->Internal->tracker->SetClock(nullptr);
}

void vgInteractionPlayer::SetTracker(vgInteractorStyleTracker* tracker) {
  Internals& in = *this->Internal;
  if (in.tracker == tracker) return;
  if (in.tracker) in.tracker->SetClock(nullptr);
  in.tracker = tracker;
  if (tracker) tracker->SetClock([now = in.now] { return *now; });
  this->Modified();
}

vgInteractorStyleTracker* vgInteractionPlayer::GetTracker() const {
  return this->Internal->tracker;
}

void vgInteractionPlayer::SetTransportToInProcess() {
  this->Domain = -1;
  this->Internal->publisher.reset();
  this->Internal->participant.reset();
  this->Internal->matched.clear();
}

void vgInteractionPlayer::SetTransportToDds(int domain) {
  this->SetTransportToInProcess();
  this->Domain = domain;
}

bool vgInteractionPlayer::Fail(const std::string& why) {
  this->LastError = why;
  vtkErrorMacro(<< why);
  return false;
}

bool vgInteractionPlayer::AddSample(const vg::record::Sample& sample) {
  if (std::holds_alternative<vg::record::Observation6Sample>(sample))
    return this->Fail("an observation6 sample is not input of the tracker style");
  try {
    vg::record::validate(sample);
  } catch (const vg::record::InvalidSample& e) {
    return this->Fail(std::string("sample refused: ") + e.what());
  }
  this->Internal->steps.emplace_back(sample);
  return true;
}

bool vgInteractionPlayer::AddJsonLine(const char* line) {
  if (!line) return this->Fail("AddJsonLine: null line");
  try {
    return this->AddSample(vg::record::from_jsonl(line));
  } catch (const std::exception& e) {
    return this->Fail(std::string("not a sample line: ") + e.what());
  }
}

bool vgInteractionPlayer::LoadRecord(const char* path) {
  if (!path) return this->Fail("LoadRecord: null path");
  std::vector<vg::record::Sample> samples;
  try {
    samples = vg::record::JsonlReader::read_all(path);
  } catch (const std::exception& e) {
    return this->Fail(e.what());
  }
  std::vector<Step> added;
  for (auto& s : samples) {
    if (std::holds_alternative<vg::record::Observation6Sample>(s))
      ++this->LeftOut;
    else
      added.emplace_back(std::move(s));
  }
  auto& steps = this->Internal->steps;
  steps.insert(steps.end(), added.begin(), added.end());
  return true;
}

bool vgInteractionPlayer::AddWait(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0 || seconds > 3600)
    return this->Fail("AddWait: " + std::to_string(seconds) + " s is not a pause (0 to 3600 s)");
  this->Internal->steps.emplace_back(Wait{seconds});
  return true;
}

void vgInteractionPlayer::ClearTimeline() {
  this->Internal->steps.clear();
  this->Played = 0;
  this->PlayedSamples = 0;
}

int vgInteractionPlayer::GetNumberOfSteps() const {
  return static_cast<int>(this->Internal->steps.size());
}

double vgInteractionPlayer::GetReplayTime() const {
  return std::chrono::duration<double>(*this->Internal->now - this->Internal->start).count();
}

void vgInteractionPlayer::Apply() {
  vgInteractorStyleTracker* tracker = this->Internal->tracker;
  tracker->ProcessInput();
  if (vtkRenderWindowInteractor* interactor = tracker->GetEventInteractor()) interactor->Render();
}

bool vgInteractionPlayer::Deliver(const vg::record::Sample& sample) {
  Internals& in = *this->Internal;
  vgTrackerInputSource* source = in.tracker->GetInputSource();
  if (this->Domain < 0) {
    source->Push(sample);
    return true;
  }
  try {
    if (!in.participant) {
      in.participant.emplace(this->Domain);
      in.publisher.emplace(*in.participant);
    }
    const auto kind = KindOf(sample);
    if (!in.matched.count(kind)) {
      in.publisher->prepare(kind);
      if (!in.publisher->wait_for_readers(kind, 1, std::chrono::seconds(5)))
        return this->Fail(
            "DDS: no reader of the tracker style matched the player's writer within 5 s "
            "(is the style listening on domain " +
            std::to_string(this->Domain) + "?)");
      in.matched.insert(kind);
    }
    const std::uint64_t expected = source->GetSeenCount() + 1;
    in.publisher->publish(sample);
    const auto deadline = Clock::now() + std::chrono::duration<double>(this->DeliveryTimeoutS);
    while (source->GetSeenCount() < expected) {
      if (Clock::now() > deadline)
        return this->Fail("DDS: sample " + std::to_string(this->PlayedSamples + 1) +
                          " did not reach the tracker style within " +
                          std::to_string(this->DeliveryTimeoutS) + " s");
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  } catch (const std::exception& e) {
    return this->Fail(std::string("DDS: ") + e.what());
  }
  return true;
}

bool vgInteractionPlayer::PlayNext() {
  Internals& in = *this->Internal;
  if (!in.tracker) return this->Fail("PlayNext: no tracker (SetTracker)");
  if (this->Played >= this->GetNumberOfSteps())
    return this->Fail("PlayNext: the timeline has ended");
  const Step& step = in.steps[static_cast<std::size_t>(this->Played)];
  if (const auto* wait = std::get_if<Wait>(&step)) {
    *in.now +=
        std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(wait->seconds));
  } else {
    const auto& sample = std::get<vg::record::Sample>(step);
    in.Advance(StampOf(sample));
    if (!this->Deliver(sample)) return false;
    ++this->PlayedSamples;
  }
  this->Apply();
  ++this->Played;
  return true;
}

bool vgInteractionPlayer::PlayUntil(int steps) {
  if (steps < this->Played || steps > this->GetNumberOfSteps())
    return this->Fail("PlayUntil(" + std::to_string(steps) + "): outside " +
                      std::to_string(this->Played) + ".." +
                      std::to_string(this->GetNumberOfSteps()));
  while (this->Played < steps) {
    if (!this->PlayNext()) return false;
  }
  return true;
}

bool vgInteractionPlayer::PlayAll() { return this->PlayUntil(this->GetNumberOfSteps()); }

void vgInteractionPlayer::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Tracker: " << this->Internal->tracker.Get() << "\n";
  os << indent << "Transport: "
     << (this->Domain < 0 ? std::string("in-process")
                          : "DDS domain " + std::to_string(this->Domain))
     << "\n";
  os << indent << "Steps: " << this->Played << " of " << this->GetNumberOfSteps() << " played ("
     << this->PlayedSamples << " samples), replay time " << this->GetReplayTime() << " s\n";
  os << indent << "LastError: " << this->LastError << "\n";
}
