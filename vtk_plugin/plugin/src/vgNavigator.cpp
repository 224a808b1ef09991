#include "vg/vtk/vgNavigator.h"

#include <algorithm>
#include <cmath>

#include <vtkCamera.h>
#include <vtkMath.h>
#include <vtkObjectFactory.h>
#include <vtkRenderer.h>

#include "vg/input/motion_shaping.hpp"
#include "vg/vtk/vgTrackerMath.h"

vtkStandardNewMacro(vgNavigator)

vgNavigator::vgNavigator() = default;
vgNavigator::~vgNavigator() = default;

void vgNavigator::Configure(const vg::scene::Navigation& navigation,
                            const vg::scene::TrackerToWorld& trackerToWorld) {
  this->Navigation = navigation;
  this->TrackerToWorld = trackerToWorld;
  this->Suspend();
}

void vgNavigator::SetRenderer(vtkRenderer* renderer) { this->Renderer = renderer; }

void vgNavigator::Suspend() {
  this->LastStampNs.reset();
  this->LastHandWorld.reset();
}

bool vgNavigator::Update(const std::array<double, 3>& positionCam, double rollDeg,
                         std::int64_t stampNs) {
  if (!this->Renderer) return false;
  // Steps longer than this (a pause in the input) are not integrated as motion.
  constexpr double kMaxStepS = 0.1;
  double dt = 0;
  if (this->LastStampNs) {
    dt = std::clamp(static_cast<double>(stampNs - *this->LastStampNs) * 1e-9, 0.0, kMaxStepS);
  }
  this->LastStampNs = stampNs;
  vtkCamera* camera = this->Renderer->GetActiveCamera();
  double up[3], back[3], right[3];
  camera->GetViewUp(up);
  camera->GetDirectionOfProjection(back);
  for (double& b : back) b = -b;
  vtkMath::Cross(up, back, right);
  vtkMath::Normalize(right);
  vtkMath::Cross(back, right, up);

  vg::input::Vec3 step{0, 0, 0};
  double turnDeg = 0;
  const auto& nav = this->Navigation;
  if (nav.mode == vg::scene::NavigationMode::Fly) {
    std::array<double, 3> offsetCam{};
    for (int i = 0; i < 3; ++i) offsetCam[i] = positionCam[i] - nav.neutral_m[i];
    auto o = vg::vtk::DirectionToWorld(this->TrackerToWorld, offsetCam);
    for (double& x : o) x *= this->TrackerToWorld.scale;
    const auto v = vg::input::fly_velocity(o, nav.dead_zone_m, nav.gain, nav.max_speed_mps);
    // The offset's world axes are read as the camera's own axes (right, up, back).
    for (int i = 0; i < 3; ++i) step[i] = (v[0] * right[i] + v[1] * up[i] + v[2] * back[i]) * dt;
    const double roll = std::abs(rollDeg) > kRollDeadZoneDeg
                            ? rollDeg - std::copysign(kRollDeadZoneDeg, rollDeg)
                            : 0.0;
    turnDeg = nav.roll_gain * roll * dt;
  } else {
    const auto hand = vg::vtk::PointToWorld(this->TrackerToWorld, positionCam);
    if (this->LastHandWorld && dt > 0) {
      vg::input::Vec3 d{};
      // The world moves with the hand: the camera moves the opposite way.
      for (int i = 0; i < 3; ++i) d[i] = -nav.gain * (hand[i] - (*this->LastHandWorld)[i]);
      step = vg::input::limit_step(d, nav.max_speed_mps, dt);
    }
    this->LastHandWorld = hand;
  }
  if (vg::input::length(step) == 0 && turnDeg == 0) return false;
  double position[3], focal[3];
  camera->GetPosition(position);
  camera->GetFocalPoint(focal);
  for (int i = 0; i < 3; ++i) {
    position[i] += step[i];
    focal[i] += step[i];
  }
  camera->SetPosition(position);
  camera->SetFocalPoint(focal);
  if (turnDeg != 0) camera->Yaw(turnDeg);
  this->Renderer->ResetCameraClippingRange();
  return true;
}

void vgNavigator::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent
     << "Mode: " << (this->Navigation.mode == vg::scene::NavigationMode::Fly ? "fly" : "grab_world")
     << "\n";
  os << indent << "DeadZone: " << this->Navigation.dead_zone_m << " Gain: " << this->Navigation.gain
     << " MaxSpeed: " << this->Navigation.max_speed_mps << "\n";
}
