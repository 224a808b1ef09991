#pragma once
// Plays a timeline of tracker samples into any VTK application that has the tracker input
// attached (vgAttachTrackerStyle, or vgInteractorStyleTracker::AttachTo), for the
// application's own interaction tests: the samples in the JSONL record format (docs/dds.md), a
// whole recorded session, and pauses. Each sample is delivered, applied on this (the render)
// thread and rendered before the next one, so a test can check the scene between any two.
//
//   vtkNew<vgInteractionPlayer> player;
//   player->SetTracker(vgAttachTrackerStyle(interactor, renderer));
//   player->LoadRecord("grab.jsonl");             // or AddJsonLine(...), AddWait(0.5)
//   player->PlayUntil(12);                        // the first 12 steps
//   ... check the scene ...
//   player->PlayAll();
//
// Transport: in-process (default; the style's input source, no DDS), or real DDS: the player
// publishes each sample as a tracker process would, on the domain the style listens to
// (SetTransportToDds; CYCLONEDDS_URI as for every Vision Graph program), and waits until the
// style's listener has received it. Time: the player gives the style its own clock, advanced
// by the samples' capture-stamp steps and by the pauses, so a silent device is lost after the
// same replayed time however loaded the machine running the test is.
#include <memory>
#include <string>

#include <vtkObject.h>
#include <vtkWrappingHints.h>

#include "vg/record/samples.hpp"

class vgInteractorStyleTracker;

class vgInteractionPlayer : public vtkObject {
 public:
  static vgInteractionPlayer* New();
  vtkTypeMacro(vgInteractionPlayer, vtkObject)
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // The attached tracker input the samples go to (held by reference). Replaces its clock with
  // the player's replay clock; the steady clock is given back when the player is deleted or
  // another tracker is set.
  void SetTracker(vgInteractorStyleTracker* tracker);
  vgInteractorStyleTracker* GetTracker() const;

  void SetTransportToInProcess();
  // The style must be listening on `domain` (vgAttachTrackerStyle(..., domain), or
  // StartListening). The player's writers join it on the first sample played.
  void SetTransportToDds(int domain);
  bool IsTransportDds() const { return this->Domain >= 0; }
  // DDS: how long a sample may take to reach the style's listener (default 3 s).
  void SetDeliveryTimeout(double seconds) { this->DeliveryTimeoutS = seconds; }

  // Timeline building. Each returns false and sets GetLastError() when the step is refused
  // (a sample the record contract refuses, a line that is not a sample, a negative pause).
  // VTK_WRAPEXCLUDE keeps the C++-only overload out of the wrapped (Python) interface, which
  // adds samples as JSONL lines.
  VTK_WRAPEXCLUDE bool AddSample(const vg::record::Sample& sample);
  bool AddJsonLine(const char* line);
  // Appends every sample of a JSONL record (vg-tracker --record, vg-echo --jsonl); refuses
  // the whole file, naming the line, when one line is bad. A record's observation6 samples
  // (what each camera saw) are not input of the style: left out, and counted.
  bool LoadRecord(const char* path);
  int GetLeftOutObservations() const { return this->LeftOut; }
  bool AddWait(double seconds);
  void ClearTimeline();

  // Playing. Each returns false at the first step that cannot be played (GetLastError()
  // names it): no tracker set, DDS cannot start, the listener did not receive a sample.
  bool PlayNext();
  bool PlayUntil(int steps);  // until GetPlayedSteps() == steps
  bool PlayAll();
  int GetNumberOfSteps() const;
  int GetPlayedSteps() const { return this->Played; }
  // Samples played so far (steps that are not pauses). (vtkTypeUInt64: wrapped for Python.)
  vtkTypeUInt64 GetPlayedSamples() const { return this->PlayedSamples; }
  // Seconds of replayed time since the first step.
  double GetReplayTime() const;

  const char* GetLastError() const { return this->LastError.c_str(); }

 protected:
  vgInteractionPlayer();
  ~vgInteractionPlayer() override;

 private:
  vgInteractionPlayer(const vgInteractionPlayer&) = delete;
  void operator=(const vgInteractionPlayer&) = delete;
  bool Fail(const std::string& why);
  bool Deliver(const vg::record::Sample& sample);
  void Apply();

  struct Internals;
  std::unique_ptr<Internals> Internal;
  int Domain{-1};
  double DeliveryTimeoutS{3.0};
  int Played{0};
  vtkTypeUInt64 PlayedSamples{0};
  int LeftOut{0};
  std::string LastError;
};
