#include "vg/vtk/vgHeadTracker.h"

#include <vtkCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkRenderWindow.h>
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

void vgHeadTracker::SetStereo(const vg::scene::Stereo& stereo) {
  this->Stereo = stereo;
  this->StereoApplied = false;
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

namespace {
int StereoTypeOf(vg::scene::StereoMode mode) {
  using vg::scene::StereoMode;
  switch (mode) {
    case StereoMode::CrystalEyes:
      return VTK_STEREO_CRYSTAL_EYES;
    case StereoMode::SplitViewportHorizontal:
      return VTK_STEREO_SPLITVIEWPORT_HORIZONTAL;
    case StereoMode::Anaglyph:
      return VTK_STEREO_ANAGLYPH;
    case StereoMode::Interlaced:
      return VTK_STEREO_INTERLACED;
    case StereoMode::Left:
      return VTK_STEREO_LEFT;
    case StereoMode::Right:
      return VTK_STEREO_RIGHT;
    case StereoMode::Off:
      break;
  }
  return 0;
}
}  // namespace

// The window renders the configured stereo type, or mono when it cannot (crystal eyes needs a
// window created with a stereo visual: vtkRenderWindow::SetStereoCapableWindow before it
// is shown, and a display that has one).
void vgHeadTracker::ApplyStereo() {
  this->StereoApplied = true;
  this->StereoActive = false;
  vtkRenderWindow* window = this->Renderer->GetRenderWindow();
  if (!window) return;
  const int type = StereoTypeOf(this->Stereo.mode);
  if (type == 0) return;  // mono: the window as the application has it
  if (type == VTK_STEREO_CRYSTAL_EYES && !window->GetStereoCapableWindow()) {
    vtkWarningMacro(<< "stereo mode crystal_eyes: the window has no stereo (quad-buffered) "
                       "visual; rendering mono");
    window->SetStereoRender(0);
    return;
  }
  window->SetStereoType(type);
  window->SetStereoRender(1);
  this->StereoActive = window->GetStereoRender() != 0;
}

void vgHeadTracker::Update(const std::array<double, 3>& positionCam) {
  if (!this->Renderer) return;
  auto eye = vg::vtk::PointToWorld(this->TrackerToWorld, positionCam);
  const auto corners = this->GetScreenCorners();
  vtkCamera* camera = this->Renderer->GetActiveCamera();
  vtkRenderWindow* window = this->Renderer->GetRenderWindow();
  if (!this->Saved) {
    this->Saved = vtkSmartPointer<vtkCamera>::New();
    this->Saved->DeepCopy(camera);
    this->SavedStereoRender = window ? window->GetStereoRender() : 0;
    this->SavedStereoType = window ? window->GetStereoType() : 0;
    this->StereoApplied = false;
  }
  if (!this->StereoApplied) this->ApplyStereo();
  camera->SetUseOffAxisProjection(true);
  camera->SetScreenBottomLeft(corners[0][0], corners[0][1], corners[0][2]);
  camera->SetScreenBottomRight(corners[1][0], corners[1][1], corners[1][2]);
  camera->SetScreenTopRight(corners[2][0], corners[2][1], corners[2][2]);
  // VTK 9.1's off-axis projection maps world -> screen itself (WorldToScreenMatrix) after
  // the camera's view transform, so the view transform must be the identity (camera at the
  // origin looking down -z, distance 1).
  camera->SetPosition(0, 0, 0);
  camera->SetFocalPoint(0, 0, -1);
  camera->SetViewUp(0, 1, 0);
  // The eyes: the eye transform's x axis is the screen's horizontal, so VTK moves each eye
  // half the separation along it; its translation is the point between the eyes.
  double r[3][3];
  vg::vtk::RotationFromEulerXYZ(this->Screen.rotation_deg, r);
  vtkNew<vtkMatrix4x4> eyes;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) eyes->SetElement(i, j, r[i][j]);
    eyes->SetElement(i, 3, eye[i]);
  }
  camera->SetEyeTransformMatrix(eyes);
  camera->SetEyeSeparation(
      this->StereoActive ? kCameraEyeSeparationScale * this->Stereo.eye_separation_m : 0.0);
  this->Renderer->ResetCameraClippingRange();
}

void vgHeadTracker::RestoreCamera() {
  if (!this->Saved || !this->Renderer) return;
  this->Renderer->GetActiveCamera()->DeepCopy(this->Saved);
  this->Saved = nullptr;
  if (vtkRenderWindow* window = this->Renderer->GetRenderWindow()) {
    window->SetStereoType(this->SavedStereoType);
    window->SetStereoRender(this->SavedStereoRender);
  }
  this->StereoActive = false;
  this->StereoApplied = false;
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
  os << indent << "Stereo: " << (this->StereoActive ? "on" : "off") << ", eye separation "
     << this->Stereo.eye_separation_m << " m\n";
}
