#include "vg/vtk/vgHeadTracker.h"

#include <vtkCamera.h>
#include <vtkObjectFactory.h>
#include <vtkRenderer.h>

#include "vg/vtk/vgTrackerMath.h"

vtkStandardNewMacro(vgHeadTracker)

vgHeadTracker::vgHeadTracker() = default;
vgHeadTracker::~vgHeadTracker() = default;

void vgHeadTracker::Configure(const vg::scene::WorkbenchScreen& screen,
                              const vg::scene::TrackerToWorld& trackerToWorld) {
  this->Screen = screen;
  this->TrackerToWorld = trackerToWorld;
}

void vgHeadTracker::SetRenderer(vtkRenderer* renderer) { this->Renderer = renderer; }

std::array<std::array<double, 3>, 3> vgHeadTracker::GetScreenCorners() const {
  double r[3][3];
  vg::vtk::RotationFromEulerXYZ(this->Screen.rotation_deg, r);
  const double hw = this->Screen.width_m / 2;
  const double hh = this->Screen.height_m / 2;
  const auto corner = [&](double x, double y) {
    std::array<double, 3> p{};
    for (int i = 0; i < 3; ++i) p[i] = this->Screen.center_m[i] + r[i][0] * x + r[i][1] * y;
    return p;
  };
  return {corner(-hw, -hh), corner(hw, -hh), corner(hw, hh)};
}

void vgHeadTracker::Update(const std::array<double, 3>& positionCam) {
  if (!this->Renderer) return;
  auto eye = vg::vtk::PointToWorld(this->TrackerToWorld, positionCam);
  const auto corners = this->GetScreenCorners();
  vtkCamera* camera = this->Renderer->GetActiveCamera();
  if (!this->Saved) {
    this->Saved = vtkSmartPointer<vtkCamera>::New();
    this->Saved->DeepCopy(camera);
  }
  camera->SetUseOffAxisProjection(true);
  camera->SetScreenBottomLeft(corners[0][0], corners[0][1], corners[0][2]);
  camera->SetScreenBottomRight(corners[1][0], corners[1][1], corners[1][2]);
  camera->SetScreenTopRight(corners[2][0], corners[2][1], corners[2][2]);
  // VTK 9.1's off-axis projection maps world -> screen itself (WorldToScreenMatrix) after
  // the camera's view transform, so the view transform must be the identity (camera at the
  // origin looking down -z); the eye is given on its own, with no stereo eye offset.
  camera->SetPosition(0, 0, 0);
  camera->SetFocalPoint(0, 0, -1);
  camera->SetViewUp(0, 1, 0);
  camera->SetEyeSeparation(0);
  camera->SetEyePosition(eye.data());
  this->Renderer->ResetCameraClippingRange();
}

void vgHeadTracker::RestoreCamera() {
  if (!this->Saved || !this->Renderer) return;
  this->Renderer->GetActiveCamera()->DeepCopy(this->Saved);
  this->Saved = nullptr;
  this->Renderer->ResetCameraClippingRange();
}

std::array<double, 3> vgHeadTracker::ViewpointOf(vtkRenderer* renderer) {
  std::array<double, 3> p{};
  vtkCamera* camera = renderer->GetActiveCamera();
  if (camera->GetUseOffAxisProjection()) {
    camera->GetEyePosition(p.data());
  } else {
    camera->GetPosition(p.data());
  }
  return p;
}

void vgHeadTracker::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Screen: " << this->Screen.width_m << " x " << this->Screen.height_m << " m\n";
}
