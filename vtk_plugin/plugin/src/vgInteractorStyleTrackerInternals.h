#pragma once
// The state behind vgInteractorStyleTracker (shared by its two source files).
#include <map>
#include <string>
#include <vector>

#include <vtkCamera.h>
#include <vtkEventData.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkSmartPointer.h>
#include <vtkWeakPointer.h>

#include "vg/input/device_health.hpp"
#include "vg/vtk/vgHeadTracker.h"
#include "vg/vtk/vgInteractorStyleTracker.h"
#include "vg/vtk/vgLaserSelector.h"
#include "vg/vtk/vgManipulator.h"
#include "vg/vtk/vgNavigator.h"
#include "vg/vtk/vgSceneView.h"
#include "vg/vtk/vgStatusOverlay.h"
#include "vg/vtk/vgTrackerInputSource.h"

inline constexpr const char* kRoles[] = {"manipulate", "navigate", "laser", "head"};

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
  // Attached beside an application's style (AttachTo).
  vtkWeakPointer<vtkRenderWindowInteractor> host;
  std::vector<unsigned long> hostTags;
  bool attached{false};
  vtkSmartPointer<vtkMatrix4x4> physicalToWorld;  // null: the interaction's tracker_to_world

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
             vgInteractorStyleTracker::Clock::time_point now);
  void ApplyPose6(vgInteractorStyleTracker& style, const vg::record::Pose6Sample& p6,
                  vgInteractorStyleTracker::Clock::time_point now);
  void ApplyPose4(const vg::scene::Roles& roles, const vg::record::Pose4Sample& p4,
                  vgInteractorStyleTracker::Clock::time_point now);
  void ApplyTrigger(vgInteractorStyleTracker& style, const vg::record::TriggerSample& tr);
  void ApplyCursor(const vg::scene::Roles& roles, const vg::record::CursorSample& c,
                   vgInteractorStyleTracker::Clock::time_point now);
  void ApplyStatus(const vg::scene::Interaction& interaction, const vg::record::StatusSample& st);
  // The roles whose devices' tracker has gone are lost.
  void ApplyGoneTrackers(const vg::scene::Interaction& interaction);
  // Lost and resumed roles: hold the last state, show it. Returns how many roles changed.
  int UpdateLostRoles(const vg::scene::Interaction& interaction,
                      vgInteractorStyleTracker::Clock::time_point now);
  void SetHand(vgInteractorStyleTracker& style, const vg::record::Pose6Sample& p6);
  void Emit(vgInteractorStyleTracker& style, unsigned long type, vtkEventDataAction action);
  void RaiseLaserEvents(vgInteractorStyleTracker& style, bool wasDragging, int clicksBefore);

  vtkNew<vtkMatrix4x4> handPhysical;
  vtkNew<vtkMatrix4x4> handWorld;
  bool haveHand{false};
  bool heard{false};  // a sample of a device that plays a role arrived (attached: overlay shown)
  // Attached: the renderer the plugin's props were added to.
  vtkSmartPointer<vtkRenderer> renderer;
};
