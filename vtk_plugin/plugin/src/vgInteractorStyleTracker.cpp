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
#include <vtkRenderWindowInteractor.h>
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

vtkStandardNewMacro(vgInteractorStyleTracker)

static_assert(std::is_same_v<vg::input::DeviceHealth::Clock, vgInteractorStyleTracker::Clock>);

namespace {
constexpr const char* kRoles[] = {"manipulate", "navigate", "laser", "head"};
}

struct vgInteractorStyleTracker::Internals {
  vtkSmartPointer<vgSceneView> view;
  vtkNew<vgTrackerInputSource> source;
  vtkNew<vgManipulator> manipulator;
  vtkNew<vgNavigator> navigator;
  vtkNew<vgLaserSelector> laser;
  vtkNew<vgHeadTracker> head;
  vtkNew<vgStatusOverlay> overlay;
  std::map<std::string, vg::input::DeviceHealth> health;  // by role
  std::map<std::string, bool> wasLost;                    // by role
  // By device, only of the devices that play a role: a peer inventing device ids cannot grow it.
  std::map<std::string, std::string> statusMessages;
  bool added{false};

  const std::string& device(const vg::scene::Interaction& in, const std::string& role) const {
    if (role == "manipulate") return in.roles.manipulate;
    if (role == "navigate") return in.roles.navigate;
    if (role == "laser") return in.roles.laser;
    return in.roles.head;
  }

  // One received sample, handed to the controllers of the roles its device plays. The samples
  // come from the input source, which has validated them (a tracking pose has its position
  // and orientation).
  void Apply(vgInteractorStyleTracker& style, const vg::record::Sample& sample,
             Clock::time_point now);
  void ApplyPose6(vgInteractorStyleTracker& style, const vg::record::Pose6Sample& p6,
                  Clock::time_point now);
  void ApplyPose4(const vg::scene::Roles& roles, const vg::record::Pose4Sample& p4,
                  Clock::time_point now);
  void ApplyTrigger(vgInteractorStyleTracker& style, const vg::record::TriggerSample& tr);
  void ApplyCursor(const vg::scene::Roles& roles, const vg::record::CursorSample& c,
                   Clock::time_point now);
  void ApplyStatus(const vg::scene::Interaction& interaction, const vg::record::StatusSample& st);
  // The roles whose devices' tracker has gone are lost.
  void ApplyGoneTrackers(const vg::scene::Interaction& interaction);
  // Lost and resumed roles: hold the last state, show it. Returns how many roles changed.
  int UpdateLostRoles(const vg::scene::Interaction& interaction, Clock::time_point now);
};

vgInteractorStyleTracker::vgInteractorStyleTracker() : Internal(std::make_unique<Internals>()) {
  this->SetInteraction(vg::scene::Interaction{});
}

vgInteractorStyleTracker::~vgInteractorStyleTracker() { this->StopListening(); }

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
    in.head->Configure(view->GetScene().screen, this->Interaction.tracker_to_world);
    in.laser->Configure(this->Interaction.laser, view->GetScene().screen);
  }
  this->SetInteraction(this->Interaction);
}

vgSceneView* vgInteractorStyleTracker::GetSceneView() const { return this->Internal->view; }

void vgInteractorStyleTracker::SetInteraction(const vg::scene::Interaction& interaction) {
  auto& in = *this->Internal;
  this->Interaction = interaction;
  vg::scene::WorkbenchScreen screen;
  if (in.view) screen = in.view->GetScene().screen;
  in.manipulator->SetGrabRadius(interaction.grab_radius_m);
  in.navigator->Configure(interaction.navigation, interaction.tracker_to_world);
  in.head->Configure(screen, interaction.tracker_to_world);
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
  if (!this->Interactor) {
    vtkErrorMacro(<< "StartInputTimer: the style has no interactor yet");
    return;
  }
  if (this->TimerId >= 0) this->Interactor->DestroyTimer(this->TimerId);
  this->TimerId = this->Interactor->CreateRepeatingTimer(static_cast<unsigned long>(intervalMs));
}

void vgInteractorStyleTracker::OnTimer() {
  if (this->ProcessInput() > 0 && this->Interactor) this->Interactor->Render();
}

void vgInteractorStyleTracker::OnMove3D(vtkEventData* data) {
  vtkEventDataDevice3D* ed = data ? data->GetAsEventDataDevice3D() : nullptr;
  if (!ed) return;
  ++this->Move3DEvents;
  // Rebuild the hand's rigid world pose from the event's position and WXYZ orientation.
  const double* p = ed->GetWorldPosition();
  const double* wxyz = ed->GetWorldOrientation();
  vtkNew<vtkTransform> t;
  t->Translate(p);
  t->RotateWXYZ(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
  this->Internal->manipulator->SetHandPose(t->GetMatrix());
  if (this->Internal->view) this->Internal->view->SyncLabels();
}

void vgInteractorStyleTracker::OnButton3D(vtkEventData* data) {
  vtkEventDataDevice3D* ed = data ? data->GetAsEventDataDevice3D() : nullptr;
  if (!ed || ed->GetInput() != vtkEventDataDeviceInput::Trigger) return;
  ++this->Button3DEvents;
  if (ed->GetAction() == vtkEventDataAction::Press) {
    this->Internal->manipulator->Press();
  } else if (ed->GetAction() == vtkEventDataAction::Release) {
    this->Internal->manipulator->Release();
  }
}

namespace {

// Sends a 3-D event through the interactor so every observer sees it; falls back to the
// style itself when there is no interactor (or the event did not reach it).
template <class Fn>
void Deliver(vtkRenderWindowInteractor* interactor, unsigned long event, vtkEventDataDevice3D* data,
             std::uint64_t& received, Fn direct) {
  const std::uint64_t before = received;
  if (interactor) interactor->InvokeEvent(event, data);
  if (received == before) direct(data);
}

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

// The manipulating hand's pose as a Move3D event (world position, pointing direction -Z and
// WXYZ orientation).
void FillMove3D(const vg::scene::TrackerToWorld& trackerToWorld, const vg::record::Pose6Sample& p6,
                vtkEventDataDevice3D* ed) {
  vtkNew<vtkMatrix4x4> hand;
  vg::vtk::DeviceToWorld(trackerToWorld, *p6.position_m, *p6.quaternion_wxyz, hand);
  ed->SetType(vtkCommand::Move3DEvent);
  ed->SetDevice(vtkEventDataDevice::RightController);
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
      vtkNew<vtkEventDataDevice3D> ed;
      FillMove3D(style.Interaction.tracker_to_world, p6, ed);
      Deliver(style.Interactor, vtkCommand::Move3DEvent, ed, style.Move3DEvents,
              [&style](vtkEventDataDevice3D* d) { style.OnMove3D(d); });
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
  if (tr.header.device == roles.manipulate) {
    vtkNew<vtkEventDataDevice3D> ed;
    ed->SetType(vtkCommand::Button3DEvent);
    ed->SetDevice(vtkEventDataDevice::RightController);
    ed->SetInput(vtkEventDataDeviceInput::Trigger);
    ed->SetAction(tr.pressed ? vtkEventDataAction::Press : vtkEventDataAction::Release);
    Deliver(style.Interactor, vtkCommand::Button3DEvent, ed, style.Button3DEvents,
            [&style](vtkEventDataDevice3D* d) { style.OnButton3D(d); });
  }
  if (tr.header.device == roles.laser) this->laser->OnTrigger(tr.pressed);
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

int vgInteractorStyleTracker::ProcessInput() {
  auto& in = *this->Internal;
  const auto now = this->Now();
  int applied = 0;
  for (const auto& sample : in.source->Drain()) {
    ++applied;
    in.Apply(*this, sample, now);
  }
  in.ApplyGoneTrackers(this->Interaction);
  applied += in.UpdateLostRoles(this->Interaction, now);
  in.overlay->SetText(this->GetStatusText());
  this->Applied += static_cast<std::uint64_t>(applied);
  return applied;
}

std::string vgInteractorStyleTracker::GetRoleState(const std::string& role) const {
  const auto& in = *this->Internal;
  if (in.device(this->Interaction, role).empty()) return "off";
  const auto it = in.health.find(role);
  if (it == in.health.end()) return "off";
  return vg::input::to_string(it->second.state(this->Now()));
}

std::uint64_t vgInteractorStyleTracker::GetLostEpisodes(const std::string& role) const {
  const auto it = this->Internal->health.find(role);
  return it == this->Internal->health.end() ? 0 : it->second.lost_episodes(this->Now());
}

std::uint64_t vgInteractorStyleTracker::GetDroppedCount() const {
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
     << " Button3D: " << this->Button3DEvents << "\n";
}
