#pragma once
// The Vision Graph interactor style: Vision Graph trackers (6-DOF mouse, 4-DOF mouse, laser
// pointer, head) drive a VTK scene. A DDS listener thread fills latest-value slots; an
// interactor timer drains them on the render thread (as ParaView's VR plugin does) and turns
// the samples into VTK 3-D events: 6-DOF poses become Move3DEvent and its trigger
// Button3DEvent (vtkEventDataDevice3D, invoked through the interactor so other observers see
// them too), which this style answers with manipulation. Navigation, laser selection and
// head tracking act directly. Roles are bound to device ids by configuration. A lost device
// holds the last state, is shown in the status overlay, and resumes when samples return;
// non-finite or absurd samples are dropped and counted.
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include <vtkInteractorStyle3D.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include "vg/scene/scene.hpp"

class vgHeadTracker;
class vgLaserSelector;
class vgManipulator;
class vgNavigator;
class vgSceneView;
class vgStatusOverlay;
class vgTrackerInputSource;

class vgInteractorStyleTracker : public vtkInteractorStyle3D {
 public:
  static vgInteractorStyleTracker* New();
  vtkTypeMacro(vgInteractorStyleTracker, vtkInteractorStyle3D)
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // The scene to drive; its renderer becomes the style's renderer and receives the cursor,
  // ray, calibration image and status overlay.
  void SetSceneView(vgSceneView* view);
  vgSceneView* GetSceneView() const;
  // Roles, tracker-to-world transform, navigation, laser and plausibility limits.
  void SetInteraction(const vg::scene::Interaction& interaction);
  const vg::scene::Interaction& GetInteraction() const { return this->Interaction; }
  // Reads the "interaction" JSON (scenes/*.json's block, or a file holding only that block).
  // Returns false and prints the located error when the file is wrong.
  bool LoadInteractionFile(const char* path);

  // Subscribes on DDS domain `domain` (loopback configuration from CYCLONEDDS_URI).
  bool StartListening(int domain);
  void StopListening();
  vgTrackerInputSource* GetInputSource() const;
  // A repeating interactor timer that calls ProcessInput and renders when something changed.
  void StartInputTimer(int intervalMs = 10);

  // Drains the input and applies it; returns the number of samples applied.
  int ProcessInput();
  // The clock that decides when a silent device counts as lost (default: steady_clock).
  // The scenario runner replaces it with the replayed session's own time.
  using Clock = std::chrono::steady_clock;
  void SetClock(std::function<Clock::time_point()> clock);

  // One line per role plus counters, as shown in the overlay.
  std::string GetStatusText() const;
  // "no samples", "initialising", "tracking" or "lost" for role "manipulate", "navigate",
  // "laser" or "head" ("off" when no device is bound to it).
  std::string GetRoleState(const std::string& role) const;
  std::uint64_t GetAppliedCount() const { return this->Applied; }
  std::uint64_t GetDroppedCount() const;
  std::uint64_t GetLostEpisodes(const std::string& role) const;
  // 3-D events this style received through the interactor.
  std::uint64_t GetMove3DEventCount() const { return this->Move3DEvents; }
  std::uint64_t GetButton3DEventCount() const { return this->Button3DEvents; }

  vgManipulator* GetManipulator() const;
  vgNavigator* GetNavigator() const;
  vgLaserSelector* GetLaserSelector() const;
  vgHeadTracker* GetHeadTracker() const;
  vgStatusOverlay* GetStatusOverlay() const;

  void OnTimer() override;
  void OnMove3D(vtkEventData* data) override;
  void OnButton3D(vtkEventData* data) override;

 protected:
  vgInteractorStyleTracker();
  ~vgInteractorStyleTracker() override;

 private:
  vgInteractorStyleTracker(const vgInteractorStyleTracker&) = delete;
  void operator=(const vgInteractorStyleTracker&) = delete;
  struct Internals;
  std::unique_ptr<Internals> Internal;
  vg::scene::Interaction Interaction;
  std::uint64_t Applied{0};
  std::uint64_t Move3DEvents{0};
  std::uint64_t Button3DEvents{0};
  int TimerId{-1};
  std::function<Clock::time_point()> Now{&Clock::now};
};
