#pragma once
// The Vision Graph interactor style: Vision Graph trackers (6-DOF mouse, 4-DOF mouse, laser
// pointer, head) drive a VTK scene. A DDS listener thread fills latest-value slots; an
// interactor timer drains them on the render thread (as ParaView's VR plugin does) and turns
// the samples into VTK 3-D events, as a vtkRenderWindowInteractor3D's device layer does: the
// manipulating device's poses become Move3DEvent and its trigger Select3DEvent
// (vtkEventDataDevice3D with a configurable vtkEventDataDevice, world poses through the
// physical-to-world matrix), invoked on the interactor. VTK's widgets consume them first
// (their priority is higher); when none takes an event, this style answers it with
// manipulation and raises StartInteractionEvent, InteractionEvent, EndInteractionEvent and
// PickEvent on itself. Navigation, laser selection and head tracking act directly.
//
// Two ways to use it: as the interactor's style (the project's viewer, where it is the whole
// interaction), or attached beside an application's own style (AttachTo, used by
// vgAttachTrackerStyle): observers on the interactor, nothing of the application replaced.
//
// Roles are bound to device ids by configuration. A lost device holds the last state, is shown
// in the status overlay, and resumes when samples return; non-finite or absurd samples are
// dropped and counted.
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include <vtkEventData.h>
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
class vtkMatrix4x4;
class vtkRenderer;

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
  // A repeating interactor timer that calls ProcessInput and renders when something changed
  // (attached: replaces the timer AttachTo started, e.g. for another interval).
  void StartInputTimer(int intervalMs = 10);

  // Beside the application's own style: adopts `renderer`'s actors (nothing of them changed,
  // later ones followed), adds observers on `interactor` (3-D events at GetEventPriority(),
  // below VTK's widgets; its own input timer's TimerEvents at a priority above everything,
  // aborted so the application's style never sees them) and starts that timer. The cursor,
  // ray, laser marker, calibration image and status overlay are added to `renderer` but
  // stay hidden until a device of a role that needs them is heard from. The interactor keeps
  // the style alive until Detach. Returns false (and changes nothing) when already attached,
  // when an argument is null or when the renderer is not in the interactor's window.
  bool AttachTo(vtkRenderWindowInteractor* interactor, vtkRenderer* renderer,
                int timerIntervalMs = 10);
  // A new style, configured (interactionJson: a file with the "interaction" block of the
  // scene format; nullptr or "": defaults), subscribed on DDS domain `domain` (< 0: VG_DOMAIN,
  // else VG_TEST_DOMAIN, else 0) and attached (AttachTo). Returns the style, held by the
  // interactor until Detach, or nullptr when the configuration, DDS or the arguments are
  // unusable: the error is reported through vtkErrorMacro and nothing was changed.
  // vgAttachTrackerStyle calls it; it is the attach of the Python module.
  static vgInteractorStyleTracker* Attach(vtkRenderWindowInteractor* interactor,
                                          vtkRenderer* renderer,
                                          const char* interactionJson = nullptr, int domain = -1,
                                          int timerIntervalMs = 10);
  // Undoes AttachTo: observers and timer removed, the plugin's props removed from the
  // renderer, every tinted actor's own property given back, actors not moved given their own
  // transform back (moved ones keep their motion on top of it), the camera as it was when
  // head tracking first changed it, the DDS subscription closed. Releases the interactor's
  // reference: the style is deleted unless the application holds one.
  void Detach();
  bool IsAttached() const;
  int GetInputTimerId() const { return this->TimerId; }  // -1: no timer
  vtkRenderWindowInteractor* GetEventInteractor() const;

  // The VTK device of the manipulating role's Move3D/Select3D events (default
  // RightController, as VTK's widgets' 3-D bindings and the VR styles expect; GenericTracker,
  // LeftController, ... for a second device or an application that binds them). Also set by
  // SetInteraction from the interaction's "event_device".
  void SetEventDevice(vtkEventDataDevice device);
  vtkEventDataDevice GetEventDevice() const { return this->EventDevice; }
  // Physical (the tracker's camera frame, metres) -> world. nullptr: the interaction's
  // tracker_to_world (the default). A scale is applied to positions; poses stay rigid.
  void SetPhysicalToWorldMatrix(vtkMatrix4x4* physicalToWorld);
  void GetPhysicalToWorldMatrix(vtkMatrix4x4* out) const;
  // Priority of the attached 3-D event observers (default 0.25: after VTK's widgets at 0.5,
  // before interactor styles at 0).
  void SetEventPriority(float priority) { this->EventPriority = priority; }
  float GetEventPriority() const { return this->EventPriority; }

  // The answers to the 3-D events (called by the style's own event handling or by the
  // attached observers). Return true when the event was used (a grab, a held object moved,
  // a release), so the observer aborts it.
  bool ProcessMove3D(vtkEventData* data);
  bool ProcessSelect3D(vtkEventData* data);

  // Drains the input and applies it; returns the number of samples applied.
  int ProcessInput();
  // The clock that decides when a silent device counts as lost (default: steady_clock).
  // The scenario runner replaces it with the replayed session's own time.
  using Clock = std::chrono::steady_clock;
  void SetClock(std::function<Clock::time_point()> clock);

  // false: the status overlay is never shown (an application with its own status display).
  // true (default): shown; attached, once a device of a role has been heard from.
  void SetStatusOverlayVisible(bool visible);
  bool GetStatusOverlayVisible() const { return this->ShowStatus; }
  // One line per role plus counters, as shown in the overlay.
  std::string GetStatusText() const;
  // "no samples", "initialising", "tracking" or "lost" for role "manipulate", "navigate",
  // "laser" or "head" ("off" when no device is bound to it).
  std::string GetRoleState(const std::string& role) const;
  // (vtkTypeUInt64: the counters are wrapped for Python, which std::uint64_t is not.)
  vtkTypeUInt64 GetAppliedCount() const { return this->Applied; }
  vtkTypeUInt64 GetDroppedCount() const;
  vtkTypeUInt64 GetLostEpisodes(const std::string& role) const;
  // 3-D events of the event device this style received through the interactor.
  vtkTypeUInt64 GetMove3DEventCount() const { return this->Move3DEvents; }
  vtkTypeUInt64 GetSelect3DEventCount() const { return this->Select3DEvents; }

  vgManipulator* GetManipulator() const;
  vgNavigator* GetNavigator() const;
  vgLaserSelector* GetLaserSelector() const;
  vgHeadTracker* GetHeadTracker() const;
  vgStatusOverlay* GetStatusOverlay() const;

  void OnTimer() override;
  void OnMove3D(vtkEventData* data) override;
  void OnSelect3D(vtkEventData* data) override;

 protected:
  vgInteractorStyleTracker();
  ~vgInteractorStyleTracker() override;

 private:
  vgInteractorStyleTracker(const vgInteractorStyleTracker&) = delete;
  void operator=(const vgInteractorStyleTracker&) = delete;
  // An attached view: follows the actors added to or removed from the renderer.
  void SyncScene();
  void HostGone();
  void Undo();  // Detach's work
  friend class vgHostObserver;
  struct Internals;
  std::unique_ptr<Internals> Internal;
  vg::scene::Interaction Interaction;
  vtkTypeUInt64 Applied{0};
  vtkTypeUInt64 Move3DEvents{0};
  vtkTypeUInt64 Select3DEvents{0};
  int TimerId{-1};
  vtkEventDataDevice EventDevice{vtkEventDataDevice::RightController};
  float EventPriority{0.25f};
  bool ShowStatus{true};
  std::function<Clock::time_point()> Now{&Clock::now};
};
