#include "vg/vtk/vgInteractorStyleTracker.h"

#include <chrono>
#include <iostream>
#include <map>
#include <sstream>

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkEventData.h>
#include <vtkMath.h>
#include <vtkMatrix4x4.h>
#include <vtkObjectFactory.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderWindowInteractor3D.h>
#include <vtkRenderer.h>
#include <vtkTransform.h>

#include "vg/dds/qos.hpp"
#include "vg/input/device_health.hpp"
#include "vg/input/sample_filter.hpp"
#include "vg/scene/scene_loader.hpp"
#include "vg/vtk/vgHeadTracker.h"
#include "vg/vtk/vgLaserSelector.h"
#include "vg/vtk/vgManipulator.h"
#include "vg/vtk/vgNavigator.h"
#include "vg/vtk/vgSceneView.h"
#include "vg/vtk/vgStatusOverlay.h"
#include "vg/vtk/vgTrackerInputSource.h"
#include "vg/vtk/vgTrackerMath.h"
#include "vgInteractorStyleTrackerInternals.h"

vtkStandardNewMacro(vgInteractorStyleTracker)

static_assert(std::is_same_v<vg::input::DeviceHealth::Clock, vgInteractorStyleTracker::Clock>);

vgInteractorStyleTracker::vgInteractorStyleTracker() : Internal(std::make_unique<Internals>()) {
  // One locator per mesh, for the laser's picks and the grab alike.
  this->Internal->manipulator->SetPickLocators(this->Internal->laser->GetPickLocators());
  this->SetInteraction(vg::scene::Interaction{});
}

vgInteractorStyleTracker::~vgInteractorStyleTracker() {
  this->Undo();
  this->StopListening();
}

void vgInteractorStyleTracker::SetSceneView(vgSceneView* view) {
  auto& in = *this->Internal;
  in.view = view;
  in.manipulator->SetSceneView(view);
  in.laser->SetSceneView(view);
  vtkRenderer* renderer = view ? view->GetRenderer() : nullptr;
  this->SetCurrentRenderer(renderer);
  in.navigator->SetRenderer(renderer);
  in.head->SetRenderer(renderer);
  if (renderer && !in.added) {
    in.manipulator->AddToRenderer(renderer);
    in.laser->AddToRenderer(renderer);
    in.overlay->AddToRenderer(renderer);
    in.added = true;
  }
  if (view) {
    view->Ignore(in.manipulator->GetCursorActor());
    view->Ignore(in.manipulator->GetRayActor());
    in.head->Configure(view->GetScene().screen, this->Interaction.tracker_to_world);
    in.laser->Configure(this->Interaction.laser, view->GetScene().screen);
  }
  this->SetInteraction(this->Interaction);
}

vgSceneView* vgInteractorStyleTracker::GetSceneView() const { return this->Internal->view; }

namespace {
// The scene format's names of the VTK devices (checked by the loader).
vtkEventDataDevice EventDeviceNamed(const std::string& name) {
  if (name == "LeftController") return vtkEventDataDevice::LeftController;
  if (name == "GenericTracker") return vtkEventDataDevice::GenericTracker;
  if (name == "HeadMountedDisplay") return vtkEventDataDevice::HeadMountedDisplay;
  return vtkEventDataDevice::RightController;
}
}  // namespace

void vgInteractorStyleTracker::SetInteraction(const vg::scene::Interaction& interaction) {
  auto& in = *this->Internal;
  this->Interaction = interaction;
  vg::scene::WorkbenchScreen screen;
  if (in.view) screen = in.view->GetScene().screen;
  in.manipulator->SetGrabRadius(interaction.grab_radius_m);
  this->EventDevice = EventDeviceNamed(interaction.event_device);
  in.navigator->Configure(interaction.navigation, interaction.tracker_to_world);
  in.head->Configure(screen, interaction.tracker_to_world);
  in.head->SetStereo(interaction.stereo);
  in.laser->Configure(interaction.laser, screen);
  if (interaction.roles.laser.empty()) in.laser->OnScreenCalibration(0, 0);  // no laser: no image
  vg::input::Limits limits;
  limits.max_position_m = interaction.max_position_m;
  limits.cursor_margin_px = interaction.cursor_margin_px;
  limits.screen_width_px = screen.width_px;
  limits.screen_height_px = screen.height_px;
  in.source->SetLimits(limits);
  in.health.clear();
  const auto lostAfter = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(interaction.lost_after_s));
  for (const char* role : kRoles) in.health.emplace(role, vg::input::DeviceHealth(lostAfter));
}

bool vgInteractorStyleTracker::LoadInteractionFile(const char* path) {
  try {
    const auto file = vg::scene::JsonFile::load(path);
    const vg::scene::JsonValue root(file);
    this->SetInteraction(root.has("interaction") ? vg::scene::parse_interaction(root["interaction"])
                                                 : vg::scene::parse_interaction(root));
  } catch (const std::exception& e) {
    vtkErrorMacro(<< e.what());
    return false;
  }
  return true;
}

bool vgInteractorStyleTracker::StartListening(int domain) {
  if (!this->Internal->source->Start(domain)) {
    vtkErrorMacro(<< this->Internal->source->GetLastError());
    return false;
  }
  return true;
}

void vgInteractorStyleTracker::StopListening() { this->Internal->source->Stop(); }

vgTrackerInputSource* vgInteractorStyleTracker::GetInputSource() const {
  return this->Internal->source;
}

void vgInteractorStyleTracker::StartInputTimer(int intervalMs) {
  vtkRenderWindowInteractor* interactor = this->GetEventInteractor();
  if (!interactor) {
    vtkErrorMacro(<< "StartInputTimer: the style has no interactor yet");
    return;
  }
  if (this->TimerId >= 0) interactor->DestroyTimer(this->TimerId);
  this->TimerId = interactor->CreateRepeatingTimer(static_cast<unsigned long>(intervalMs));
}

void vgInteractorStyleTracker::OnTimer() {
  vtkRenderWindowInteractor* interactor = this->GetEventInteractor();
  if (this->ProcessInput() > 0 && interactor) interactor->Render();
}

void vgInteractorStyleTracker::OnMove3D(vtkEventData* data) { this->ProcessMove3D(data); }

void vgInteractorStyleTracker::OnSelect3D(vtkEventData* data) { this->ProcessSelect3D(data); }

namespace {
// The rigid world pose of a 3-D event: its position and WXYZ (degrees, axis) orientation.
void PoseOfEvent(vtkEventDataDevice3D* ed, vtkMatrix4x4* out) {
  const double* p = ed->GetWorldPosition();
  const double* wxyz = ed->GetWorldOrientation();
  vtkNew<vtkTransform> t;
  t->Translate(p);
  t->RotateWXYZ(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
  out->DeepCopy(t->GetMatrix());
}
}  // namespace

bool vgInteractorStyleTracker::ProcessMove3D(vtkEventData* data) {
  vtkEventDataDevice3D* ed = data ? data->GetAsEventDataDevice3D() : nullptr;
  if (!ed || ed->GetDevice() != this->EventDevice) return false;
  ++this->Move3DEvents;
  vtkNew<vtkMatrix4x4> hand;
  PoseOfEvent(ed, hand);
  if (!this->Internal->manipulator->SetHandPose(hand)) return false;
  if (this->Internal->view) this->Internal->view->SyncLabels();
  this->InvokeEvent(vtkCommand::InteractionEvent, nullptr);
  return true;
}

bool vgInteractorStyleTracker::ProcessSelect3D(vtkEventData* data) {
  vtkEventDataDevice3D* ed = data ? data->GetAsEventDataDevice3D() : nullptr;
  if (!ed || ed->GetDevice() != this->EventDevice) return false;
  ++this->Select3DEvents;
  auto& in = *this->Internal;
  if (ed->GetAction() == vtkEventDataAction::Press) {
    this->SyncScene();
    vtkNew<vtkMatrix4x4> hand;
    PoseOfEvent(ed, hand);
    in.manipulator->ShowHand(hand);
    if (in.manipulator->GetGrabbed() || !in.manipulator->Press()) return false;
    vtkActor* grabbed = in.manipulator->GetGrabbed();
    this->InvokeEvent(vtkCommand::PickEvent, grabbed);
    this->InvokeEvent(vtkCommand::StartInteractionEvent, nullptr);
    return true;
  }
  if (ed->GetAction() == vtkEventDataAction::Release && in.manipulator->GetGrabbed()) {
    in.manipulator->Release();
    this->InvokeEvent(vtkCommand::EndInteractionEvent, nullptr);
    return true;
  }
  return false;
}

namespace {

void WorldOrientationWXYZ(vtkMatrix4x4* m, double wxyz[4]) {
  double r[3][3];
  vg::vtk::RotationOf(m, r);
  double q[4];
  vtkMath::Matrix3x3ToQuaternion(r, q);
  const double angle = 2.0 * std::acos(std::clamp(q[0], -1.0, 1.0));
  const double s = std::sqrt(std::max(0.0, 1.0 - q[0] * q[0]));
  wxyz[0] = vtkMath::DegreesFromRadians(angle);
  wxyz[1] = s > 1e-9 ? q[1] / s : 1.0;
  wxyz[2] = s > 1e-9 ? q[2] / s : 0.0;
  wxyz[3] = s > 1e-9 ? q[3] / s : 0.0;
}

}  // namespace

void vgInteractorStyleTracker::SetClock(std::function<Clock::time_point()> clock) {
  this->Now = clock ? std::move(clock) : std::function<Clock::time_point()>(&Clock::now);
}

namespace {

// A device's world pose as the data of a 3-D event (world position, pointing direction -Z and
// WXYZ orientation), as VTK's VR interactors fill it.
void FillDevice3D(unsigned long type, vtkEventDataDevice device, vtkMatrix4x4* hand,
                  vtkEventDataDevice3D* ed) {
  ed->SetType(static_cast<int>(type));
  ed->SetDevice(device);
  const double pos[3] = {hand->GetElement(0, 3), hand->GetElement(1, 3), hand->GetElement(2, 3)};
  const double dir[3] = {-hand->GetElement(0, 2), -hand->GetElement(1, 2), -hand->GetElement(2, 2)};
  double wxyz[4];
  WorldOrientationWXYZ(hand, wxyz);
  ed->SetWorldPosition(pos);
  ed->SetWorldDirection(dir);
  ed->SetWorldOrientation(wxyz);
}

}  // namespace

void vgInteractorStyleTracker::Internals::ApplyPose6(vgInteractorStyleTracker& style,
                                                     const vg::record::Pose6Sample& p6,
                                                     Clock::time_point now) {
  const auto& roles = style.Interaction.roles;
  const std::string& dev = p6.header.device;
  const bool tracking = p6.state == vg::record::TrackingState::Tracking;
  if (dev == roles.manipulate) {
    this->health.at("manipulate").on_sample(p6.state, now);
    if (tracking) {
      this->SetHand(style, p6);
      this->Emit(style, vtkCommand::Move3DEvent, vtkEventDataAction::Unknown);
    } else {
      this->manipulator->Suspend();
    }
  }
  if (dev == roles.navigate) {
    this->health.at("navigate").on_sample(p6.state, now);
    if (tracking) {
      const double roll = p6.euler_deg ? (*p6.euler_deg)[2] : 0.0;
      this->navigator->Update(*p6.position_m, roll, p6.header.capture_ns);
    } else {
      this->navigator->Suspend();
    }
  }
  if (dev == roles.head) {
    this->health.at("head").on_sample(p6.state, now);
    if (tracking) this->head->Update(*p6.position_m);
  }
}

void vgInteractorStyleTracker::Internals::ApplyPose4(const vg::scene::Roles& roles,
                                                     const vg::record::Pose4Sample& p4,
                                                     Clock::time_point now) {
  const std::string& dev = p4.header.device;
  const bool tracking = p4.state == vg::record::TrackingState::Tracking;
  if (dev == roles.navigate) {
    this->health.at("navigate").on_sample(p4.state, now);
    if (tracking) {
      this->navigator->Update(*p4.position_m, *p4.roll_deg, p4.header.capture_ns);
    } else {
      this->navigator->Suspend();
    }
  }
  if (dev == roles.head) {
    this->health.at("head").on_sample(p4.state, now);
    if (tracking) this->head->Update(*p4.position_m);
  }
}

void vgInteractorStyleTracker::Internals::ApplyTrigger(vgInteractorStyleTracker& style,
                                                       const vg::record::TriggerSample& tr) {
  const auto& roles = style.Interaction.roles;
  if (tr.header.device == roles.manipulate && this->haveHand) {
    this->Emit(style, vtkCommand::Select3DEvent,
               tr.pressed ? vtkEventDataAction::Press : vtkEventDataAction::Release);
  }
  if (tr.header.device == roles.laser) this->laser->OnTrigger(tr.pressed);
}

// The hand's physical pose [R(q) | p] and its world pose P2W * physical, kept rigid (a scale
// of P2W applies to the position only).
void vgInteractorStyleTracker::Internals::SetHand(vgInteractorStyleTracker& style,
                                                  const vg::record::Pose6Sample& p6) {
  const auto& q = *p6.quaternion_wxyz;
  const double quat[4] = {q[0], q[1], q[2], q[3]};
  double r[3][3];
  vtkMath::QuaternionToMatrix3x3(quat, r);
  this->handPhysical->Identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) this->handPhysical->SetElement(i, j, r[i][j]);
    this->handPhysical->SetElement(i, 3, (*p6.position_m)[i]);
  }
  vtkNew<vtkMatrix4x4> p2w;
  style.GetPhysicalToWorldMatrix(p2w);
  vtkMatrix4x4::Multiply4x4(p2w, this->handPhysical, this->handWorld);
  double rw[3][3];
  vg::vtk::RotationOf(this->handWorld, rw);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) this->handWorld->SetElement(i, j, rw[i][j]);
  }
  this->haveHand = true;
  this->manipulator->ShowHand(this->handWorld);  // the device's own model: always follows
}

// The device layer: the hand's current pose as a VTK 3-D event on the interactor, for its
// observers by priority (widgets, then this style); an observer that uses it aborts it.
void vgInteractorStyleTracker::Internals::Emit(vgInteractorStyleTracker& style, unsigned long type,
                                               vtkEventDataAction action) {
  vtkRenderWindowInteractor* interactor = style.GetEventInteractor();
  if (!interactor) return;
  vtkNew<vtkEventDataDevice3D> ed;
  FillDevice3D(type, style.EventDevice, this->handWorld, ed);
  if (type == vtkCommand::Select3DEvent) {
    ed->SetInput(vtkEventDataDeviceInput::Trigger);
    ed->SetAction(action);
  }
  if (auto* i3 = vtkRenderWindowInteractor3D::SafeDownCast(interactor)) {
    const int pointer = static_cast<int>(style.EventDevice);
    i3->SetPhysicalEventPose(this->handPhysical, pointer);
    i3->SetWorldEventPose(this->handWorld, pointer);
  }
  interactor->InvokeEvent(type, ed);
}

void vgInteractorStyleTracker::Internals::ApplyCursor(const vg::scene::Roles& roles,
                                                      const vg::record::CursorSample& c,
                                                      Clock::time_point now) {
  if (c.header.device != roles.laser) return;
  this->health.at("laser").on_sample(vg::record::TrackingState::Tracking, now);
  const auto px = c.screen_px.value_or(std::array<double, 2>{0, 0});
  this->laser->OnCursor(c.visible && c.screen_px.has_value(), px[0], px[1], c.header.capture_ns);
}

void vgInteractorStyleTracker::Internals::ApplyStatus(const vg::scene::Interaction& interaction,
                                                      const vg::record::StatusSample& st) {
  bool plays_a_role = false;
  for (const char* role : kRoles)
    plays_a_role |= this->device(interaction, role) == st.header.device;
  if (!plays_a_role) return;
  std::ostringstream msg;
  msg << vg::to_string(st.state);
  if (st.algorithm_rate_hz > 0) msg << ", " << static_cast<int>(st.algorithm_rate_hz) << " Hz";
  if (!st.message.empty()) msg << ", " << st.message;
  this->statusMessages[st.header.device] = msg.str();
}

void vgInteractorStyleTracker::Internals::Apply(vgInteractorStyleTracker& style,
                                                const vg::record::Sample& sample,
                                                Clock::time_point now) {
  const auto& roles = style.Interaction.roles;
  const std::string& device =
      std::visit([](const auto& x) -> const std::string& { return x.header.device; }, sample);
  if (!roles.laser.empty() && device == roles.laser) this->laser->OnDeviceSeen();
  for (const char* role : kRoles) this->heard |= this->device(style.Interaction, role) == device;
  if (const auto* p6 = std::get_if<vg::record::Pose6Sample>(&sample)) {
    this->ApplyPose6(style, *p6, now);
  } else if (const auto* p4 = std::get_if<vg::record::Pose4Sample>(&sample)) {
    this->ApplyPose4(roles, *p4, now);
  } else if (const auto* tr = std::get_if<vg::record::TriggerSample>(&sample)) {
    this->ApplyTrigger(style, *tr);
  } else if (const auto* c = std::get_if<vg::record::CursorSample>(&sample)) {
    this->ApplyCursor(roles, *c, now);
  } else if (const auto* s = std::get_if<vg::record::ScreenSample>(&sample)) {
    if (s->header.device == roles.laser)
      this->laser->OnScreenCalibration(s->screen_width, s->screen_height);
  } else if (const auto* st = std::get_if<vg::record::StatusSample>(&sample)) {
    this->ApplyStatus(style.Interaction, *st);
  }
}

// A tracker gone (its DDS writers' lease expired, or they left): only the roles of its
// devices are lost.
void vgInteractorStyleTracker::Internals::ApplyGoneTrackers(
    const vg::scene::Interaction& interaction) {
  for (const auto& gone : this->source->TakeGoneDevices()) {
    for (const char* role : kRoles) {
      if (this->device(interaction, role) == gone) this->health.at(role).on_tracker_gone();
    }
  }
}

int vgInteractorStyleTracker::Internals::UpdateLostRoles(const vg::scene::Interaction& interaction,
                                                         Clock::time_point now) {
  int changed = 0;
  for (const char* role : kRoles) {
    if (this->device(interaction, role).empty()) continue;
    const bool lost = this->health.at(role).state(now) == vg::input::DeviceState::Lost;
    bool& was = this->wasLost[role];
    if (lost == was) continue;
    if (std::string(role) == "manipulate") {
      this->manipulator->SetLost(lost);
      if (lost) this->manipulator->Suspend();
    } else if (std::string(role) == "navigate" && lost) {
      this->navigator->Suspend();
    }
    was = lost;
    ++changed;  // the view changes (cursor colour, overlay)
  }
  return changed;
}

// The laser's drag and clicks as the style's interaction and pick events.
void vgInteractorStyleTracker::Internals::RaiseLaserEvents(vgInteractorStyleTracker& style,
                                                           bool wasDragging, int clicksBefore) {
  if (this->laser->GetClickCount() != clicksBefore) {
    style.InvokeEvent(vtkCommand::PickEvent, this->view ? this->view->GetSelected() : nullptr);
  }
  const bool dragging = this->laser->IsDragging();
  if (dragging && !wasDragging) style.InvokeEvent(vtkCommand::StartInteractionEvent, nullptr);
  if (dragging && wasDragging) style.InvokeEvent(vtkCommand::InteractionEvent, nullptr);
  if (!dragging && wasDragging) style.InvokeEvent(vtkCommand::EndInteractionEvent, nullptr);
}

void vgInteractorStyleTracker::SyncScene() {
  auto& in = *this->Internal;
  if (!in.view || !in.view->Sync()) return;
  in.laser->RefreshPickList();
  vtkActor* held = in.manipulator->GetGrabbed();
  if (held && !in.view->Contains(held)) {
    in.manipulator->Release();
    this->InvokeEvent(vtkCommand::EndInteractionEvent, nullptr);
  }
}

int vgInteractorStyleTracker::ProcessInput() {
  auto& in = *this->Internal;
  const auto now = this->Now();
  this->SyncScene();
  int applied = 0;
  for (const auto& sample : in.source->Drain()) {
    ++applied;
    const bool wasDragging = in.laser->IsDragging();
    const int clicks = in.laser->GetClickCount();
    in.Apply(*this, sample, now);
    in.RaiseLaserEvents(*this, wasDragging, clicks);
  }
  in.ApplyGoneTrackers(this->Interaction);
  applied += in.UpdateLostRoles(this->Interaction, now);
  in.overlay->SetText(this->GetStatusText());
  in.overlay->SetVisibility(this->ShowStatus && (!in.attached || in.heard));
  this->Applied += static_cast<std::uint64_t>(applied);
  return applied;
}

void vgInteractorStyleTracker::SetStatusOverlayVisible(bool visible) {
  this->ShowStatus = visible;
  auto& in = *this->Internal;
  in.overlay->SetVisibility(visible && (!in.attached || in.heard));
}

std::string vgInteractorStyleTracker::GetRoleState(const std::string& role) const {
  const auto& in = *this->Internal;
  if (in.device(this->Interaction, role).empty()) return "off";
  const auto it = in.health.find(role);
  if (it == in.health.end()) return "off";
  return vg::input::to_string(it->second.state(this->Now()));
}

vtkTypeUInt64 vgInteractorStyleTracker::GetLostEpisodes(const std::string& role) const {
  const auto it = this->Internal->health.find(role);
  return it == this->Internal->health.end() ? 0 : it->second.lost_episodes(this->Now());
}

vtkTypeUInt64 vgInteractorStyleTracker::GetDroppedCount() const {
  return this->Internal->source->GetStats().dropped;
}

std::string vgInteractorStyleTracker::GetStatusText() const {
  const auto& in = *this->Internal;
  std::ostringstream out;
  for (const char* role : kRoles) {
    const std::string& dev = in.device(this->Interaction, role);
    if (dev.empty()) continue;
    const std::string state = this->GetRoleState(role);
    out << role << " (" << dev << "): " << state;
    if (state == "lost") out << " - holding last state";
    if (std::string(role) == "laser" && !in.laser->IsCalibrated()) out << ", no screen calibration";
    if (const auto m = in.statusMessages.find(dev); m != in.statusMessages.end()) {
      out << " [tracker: " << m->second << "]";
    }
    out << "\n";
  }
  const auto stats = in.source->GetStats();
  out << "samples " << stats.accepted << ", dropped " << stats.dropped;
  if (stats.dropped > 0) out << " (last: " << stats.last_drop_reason << ")";
  if (!stats.qos_problem.empty()) out << "\nDDS: " << stats.qos_problem;
  if (stats.over_device_limit > 0) {
    out << "\nDDS: " << stats.over_device_limit << " samples of new devices refused (at most "
        << vg::dds::kMaxReaderInstances << " devices a topic)";
  }
  return out.str();
}

vgManipulator* vgInteractorStyleTracker::GetManipulator() const {
  return this->Internal->manipulator;
}
vgNavigator* vgInteractorStyleTracker::GetNavigator() const { return this->Internal->navigator; }
vgLaserSelector* vgInteractorStyleTracker::GetLaserSelector() const {
  return this->Internal->laser;
}
vgHeadTracker* vgInteractorStyleTracker::GetHeadTracker() const { return this->Internal->head; }
vgStatusOverlay* vgInteractorStyleTracker::GetStatusOverlay() const {
  return this->Internal->overlay;
}

void vgInteractorStyleTracker::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Roles: manipulate=" << this->Interaction.roles.manipulate
     << " navigate=" << this->Interaction.roles.navigate
     << " laser=" << this->Interaction.roles.laser << " head=" << this->Interaction.roles.head
     << "\n";
  os << indent << "Applied: " << this->Applied << " Move3D: " << this->Move3DEvents
     << " Select3D: " << this->Select3DEvents << "\n";
  os << indent << "Attached: " << (this->Internal->attached ? "yes" : "no")
     << " EventDevice: " << static_cast<int>(this->EventDevice)
     << " EventPriority: " << this->EventPriority << " InputTimer: " << this->TimerId << "\n";
}
