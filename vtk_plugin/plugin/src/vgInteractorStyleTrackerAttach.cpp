// vgInteractorStyleTracker beside an application's own interactor style: observers on the
// interactor, the plugin's props in the application's renderer, and the way back (Detach).
#include <cstdlib>
#include <string>

#include <vtkCommand.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkOutputWindow.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include "vg/vtk/vgInteractorStyleTracker.h"
#include "vg/vtk/vgTrackerMath.h"
#include "vgInteractorStyleTrackerInternals.h"

// The attached style's observer on the interactor. It holds the style (the interactor owns
// the observer, so the interactor keeps the style alive until Detach removes it).
class vgHostObserver : public vtkCommand {
 public:
  static vgHostObserver* New() { return new vgHostObserver; }
  vtkTypeMacro(vgHostObserver, vtkCommand)
  vtkSmartPointer<vgInteractorStyleTracker> Style;

  void Execute(vtkObject* caller, unsigned long event, void* callData) override {
    vgInteractorStyleTracker* style = this->Style;
    if (!style) return;
    const bool ownTick = event == vtkCommand::TimerEvent && callData &&
                         *static_cast<int*>(callData) == style->TimerId;
    if (this->GetPassiveObserver()) {
      if (ownTick) this->Tick(style, caller);
      return;
    }
    switch (event) {
      case vtkCommand::TimerEvent:
        if (ownTick) this->SetAbortFlag(1);  // the application's style never sees it
        break;
      case vtkCommand::Move3DEvent:
        if (style->ProcessMove3D(static_cast<vtkEventData*>(callData))) this->SetAbortFlag(1);
        break;
      case vtkCommand::Select3DEvent:
        if (style->ProcessSelect3D(static_cast<vtkEventData*>(callData))) this->SetAbortFlag(1);
        break;
      case vtkCommand::DeleteEvent:
        style->HostGone();
        break;
      default:
        break;
    }
  }

 protected:
  vgHostObserver() = default;

 private:
  // The style's own timer tick, seen first by the passive observer (it runs even while the
  // application's style holds the interactor's focus in a mouse drag, when no other observer
  // does). A camera style in a drag answers every TimerEvent it sees by repeating its last
  // mouse step (vtkInteractorStyle::OnTimer); with the last event position set to the current
  // one that step is zero. Without a focus holder the second observer aborts the tick.
  static void Tick(vgInteractorStyleTracker* style, vtkObject* caller) {
    if (auto* interactor = vtkRenderWindowInteractor::SafeDownCast(caller)) {
      interactor->SetLastEventPosition(interactor->GetEventPosition());
    }
    style->OnTimer();
  }
};

namespace {
// Above any observer an application or VTK installs (styles 0, widgets 0.5, ...).
constexpr float kTimerPriority = 100.0f;
}  // namespace

namespace {
int DomainFromEnvironment() {
  for (const char* name : {"VG_DOMAIN", "VG_TEST_DOMAIN"}) {
    if (const char* v = std::getenv(name)) {
      try {
        return std::stoi(v);
      } catch (const std::exception&) {
        vtkOutputWindowDisplayErrorText((std::string(name) + " is not a number").c_str());
      }
    }
  }
  return 0;
}
}  // namespace

vgInteractorStyleTracker* vgInteractorStyleTracker::Attach(vtkRenderWindowInteractor* interactor,
                                                           vtkRenderer* renderer,
                                                           const char* interactionJson, int domain,
                                                           int timerIntervalMs) {
  if (!interactor || !renderer) {
    vtkOutputWindowDisplayErrorText(
        "vgInteractorStyleTracker::Attach: the interactor and the renderer must not be null");
    return nullptr;
  }
  // Everything that can fail comes before the application is touched.
  vtkNew<vgInteractorStyleTracker> style;
  if (interactionJson && *interactionJson && !style->LoadInteractionFile(interactionJson))
    return nullptr;
  if (!style->StartListening(domain >= 0 ? domain : DomainFromEnvironment())) return nullptr;
  if (!style->AttachTo(interactor, renderer, timerIntervalMs)) {
    style->StopListening();
    return nullptr;
  }
  return style;  // the interactor's observer holds it now
}

bool vgInteractorStyleTracker::AttachTo(vtkRenderWindowInteractor* interactor,
                                        vtkRenderer* renderer, int timerIntervalMs) {
  auto& in = *this->Internal;
  if (in.attached || this->Interactor) {
    vtkErrorMacro(<< "AttachTo: the style is already attached to an interactor");
    return false;
  }
  if (!interactor || !renderer) {
    vtkErrorMacro(<< "AttachTo: the interactor and the renderer must not be null");
    return false;
  }
  if (!interactor->GetRenderWindow() || !interactor->GetRenderWindow()->HasRenderer(renderer)) {
    vtkErrorMacro(<< "AttachTo: the renderer is not in the interactor's render window");
    return false;
  }
  // Hidden until a device of a role that needs them is heard from.
  in.laser->SetCalibrationBeforeContact(false);
  in.overlay->SetVisibility(false);
  vtkNew<vgSceneView> view;
  view->Ignore(in.manipulator->GetCursorActor());
  view->Ignore(in.manipulator->GetRayActor());
  view->Adopt(renderer);
  this->SetSceneView(view);
  in.renderer = renderer;

  vtkNew<vgHostObserver> ticker;  // passive: runs before any other observer, cannot abort
  ticker->Style = this;
  ticker->PassiveObserverOn();
  vtkNew<vgHostObserver> observer;
  observer->Style = this;
  in.host = interactor;
  in.attached = true;
  in.hostTags = {interactor->AddObserver(vtkCommand::TimerEvent, ticker, kTimerPriority),
                 interactor->AddObserver(vtkCommand::TimerEvent, observer, kTimerPriority),
                 interactor->AddObserver(vtkCommand::Move3DEvent, observer, this->EventPriority),
                 interactor->AddObserver(vtkCommand::Select3DEvent, observer, this->EventPriority),
                 interactor->AddObserver(vtkCommand::DeleteEvent, observer, kTimerPriority)};
  this->TimerId = interactor->CreateRepeatingTimer(static_cast<unsigned long>(timerIntervalMs));
  return true;
}

void vgInteractorStyleTracker::HostGone() {
  this->Internal->host = nullptr;
  this->Internal->hostTags.clear();
  this->TimerId = -1;
}

void vgInteractorStyleTracker::Detach() {
  if (!this->Internal->attached) return;
  // The last reference may be the observer's: keep the style alive to the end of Detach.
  vtkSmartPointer<vgInteractorStyleTracker> self = this;
  this->Undo();
}

void vgInteractorStyleTracker::Undo() {
  auto& in = *this->Internal;
  if (!in.attached) return;
  in.attached = false;
  this->StopListening();
  if (vtkRenderWindowInteractor* host = in.host) {
    if (this->TimerId >= 0) host->DestroyTimer(this->TimerId);
    for (unsigned long tag : in.hostTags) host->RemoveObserver(tag);
  }
  in.hostTags.clear();
  in.host = nullptr;
  this->TimerId = -1;
  if (in.renderer) {
    in.manipulator->RemoveFromRenderer(in.renderer);
    in.laser->RemoveFromRenderer();
    in.overlay->RemoveFromRenderer(in.renderer);
  }
  in.added = false;  // a later AttachTo adds them again
  in.head->RestoreCamera();
  if (in.view) in.view->Restore();
  in.renderer = nullptr;
}

bool vgInteractorStyleTracker::IsAttached() const { return this->Internal->attached; }

vtkRenderWindowInteractor* vgInteractorStyleTracker::GetEventInteractor() const {
  return this->Internal->attached ? this->Internal->host.GetPointer() : this->Interactor;
}

void vgInteractorStyleTracker::SetEventDevice(vtkEventDataDevice device) {
  this->EventDevice = device;
}

void vgInteractorStyleTracker::SetPhysicalToWorldMatrix(vtkMatrix4x4* physicalToWorld) {
  if (!physicalToWorld) {
    this->Internal->physicalToWorld = nullptr;
    return;
  }
  this->Internal->physicalToWorld = vtkSmartPointer<vtkMatrix4x4>::New();
  this->Internal->physicalToWorld->DeepCopy(physicalToWorld);
}

void vgInteractorStyleTracker::GetPhysicalToWorldMatrix(vtkMatrix4x4* out) const {
  if (this->Internal->physicalToWorld) {
    out->DeepCopy(this->Internal->physicalToWorld);
    return;
  }
  vg::vtk::PhysicalToWorldMatrix(this->Interaction.tracker_to_world, out);
}
