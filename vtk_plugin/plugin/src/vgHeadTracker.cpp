#include "vg/vtk/vgHeadTracker.h"

#include <algorithm>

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

namespace {
void TransformPoint(vtkMatrix4x4* m, const std::array<double, 3>& p, double out[3]) {
  const double in[4] = {p[0], p[1], p[2], 1.0};
  double h[4];
  m->MultiplyPoint(in, h);
  for (int i = 0; i < 3; ++i) out[i] = h[i] / h[3];
}
}  // namespace

// The eyes' frame in view coordinates: its x axis is the screen's horizontal, so VTK moves
// each eye half the separation along it; its origin is the point between the eyes.
void vgHeadTracker::EyeMatrix(const double eye[3], vtkMatrix4x4* out) const {
  double r[3][3];
  vg::vtk::RotationFromEulerXYZ(this->Screen.rotation_deg, r);
  out->Identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      double v = 0;
      for (int k = 0; k < 3; ++k) v += this->Anchor->GetElement(i, k) * r[k][j];
      out->SetElement(i, j, v);
    }
    out->SetElement(i, 3, eye[i]);
  }
}

void vgHeadTracker::Update(const std::array<double, 3>& positionCam) {
  if (!this->Renderer) return;
  const auto eye = vg::vtk::PointToWorld(this->TrackerToWorld, positionCam);
  const auto corners = this->GetScreenCorners();
  vtkCamera* camera = this->Renderer->GetActiveCamera();
  vtkRenderWindow* window = this->Renderer->GetRenderWindow();
  if (!this->Saved) {
    this->Saved = vtkSmartPointer<vtkCamera>::New();
    this->Saved->DeepCopy(camera);
    this->SavedStereoRender = window ? window->GetStereoRender() : 0;
    this->SavedStereoType = window ? window->GetStereoType() : 0;
    this->StereoApplied = false;
    this->Anchor->DeepCopy(camera->GetViewTransformMatrix());
  }
  if (!this->StereoApplied) this->ApplyStereo();
  // VTK 9.1's off-axis projection maps its screen frame after the camera's view transform:
  // the screen and the eyes are given in the view coordinates of the camera as it was when
  // head tracking started, so the camera itself is not touched and the first view is the
  // world's screen seen from the head; the camera's later moves move the scene behind the
  // (physical) screen.
  double bl[3], br[3], tr[3], e[3];
  TransformPoint(this->Anchor, corners[0], bl);
  TransformPoint(this->Anchor, corners[1], br);
  TransformPoint(this->Anchor, corners[2], tr);
  TransformPoint(this->Anchor, eye, e);
  camera->SetUseOffAxisProjection(true);
  camera->SetScreenBottomLeft(bl);
  camera->SetScreenBottomRight(br);
  camera->SetScreenTopRight(tr);
  vtkNew<vtkMatrix4x4> eyes;
  this->EyeMatrix(e, eyes);
  camera->SetEyeTransformMatrix(eyes);
  // VTK shrinks the eyes' offset by the camera's distance when that is under 1.
  const double shrink = std::min(1.0, std::max(camera->GetDistance(), 1e-9));
  camera->SetEyeSeparation(this->StereoActive
                               ? kCameraEyeSeparationScale * this->Stereo.eye_separation_m / shrink
                               : 0.0);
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
  if (!camera->GetUseOffAxisProjection()) {
    camera->GetPosition(p.data());
    return p;
  }
  // The eye is in view coordinates: back to the world through the camera's view transform.
  std::array<double, 3> eye{};
  camera->GetEyePosition(eye.data());
  vtkNew<vtkMatrix4x4> toWorld;
  vtkMatrix4x4::Invert(camera->GetViewTransformMatrix(), toWorld);
  TransformPoint(toWorld, eye, p.data());
  return p;
}

void vgHeadTracker::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Screen: " << this->Screen.width_m << " x " << this->Screen.height_m << " m\n";
  os << indent << "Stereo: " << (this->StereoActive ? "on" : "off") << ", eye separation "
     << this->Stereo.eye_separation_m << " m\n";
}
