#include "vg/vtk/vgManipulator.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <vtkActor.h>
#include <vtkLineSource.h>
#include <vtkMatrix4x4.h>
#include <vtkObjectFactory.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>

#include "vg/vtk/vgPickLocators.h"
#include "vg/vtk/vgSceneView.h"

vtkStandardNewMacro(vgManipulator)

vgManipulator::vgManipulator() : Locators(vtkSmartPointer<vgPickLocators>::New()) {
  vtkNew<vtkSphereSource> ball;
  ball->SetRadius(0.008);
  vtkNew<vtkPolyDataMapper> ballMapper;
  ballMapper->SetInputConnection(ball->GetOutputPort());
  this->Cursor->SetMapper(ballMapper);
  this->Cursor->SetPickable(false);
  this->Cursor->VisibilityOff();
  // The ray points along the device's -z: the LEDs face the camera, so -z points from the
  // hand towards the screen and into the scene.
  vtkNew<vtkLineSource> line;
  line->SetPoint1(0, 0, 0);
  line->SetPoint2(0, 0, -1);
  vtkNew<vtkPolyDataMapper> lineMapper;
  lineMapper->SetInputConnection(line->GetOutputPort());
  this->Ray->SetMapper(lineMapper);
  this->Ray->SetPickable(false);
  this->Ray->VisibilityOff();
  this->Ray->GetProperty()->SetLineWidth(2);
  this->SetLost(false);
}

vgManipulator::~vgManipulator() = default;

void vgManipulator::SetSceneView(vgSceneView* view) { this->View = view; }

void vgManipulator::SetPickLocators(vgPickLocators* locators) {
  this->OwnLocators = locators == nullptr;
  this->Locators = locators ? locators : vtkSmartPointer<vgPickLocators>::New().Get();
}

vgPickLocators* vgManipulator::GetPickLocators() const { return this->Locators; }

void vgManipulator::AddToRenderer(vtkRenderer* renderer) {
  renderer->AddActor(this->Cursor);
  renderer->AddActor(this->Ray);
}

void vgManipulator::RemoveFromRenderer(vtkRenderer* renderer) {
  renderer->RemoveActor(this->Cursor);
  renderer->RemoveActor(this->Ray);
}

void vgManipulator::SetLost(bool lost) {
  double colour[3] = {lost ? 0.9 : 1.0, lost ? 0.1 : 1.0, lost ? 0.1 : 1.0};
  this->Cursor->GetProperty()->SetColor(colour);
  this->Ray->GetProperty()->SetColor(colour);
}

void vgManipulator::ShowHand(vtkMatrix4x4* world) {
  this->Hand->DeepCopy(world);
  this->HaveHand = true;
  this->Cursor->SetUserMatrix(this->Hand);
  vtkNew<vtkMatrix4x4> rayPose;
  rayPose->DeepCopy(world);
  for (int i = 0; i < 3; ++i) rayPose->SetElement(i, 2, world->GetElement(i, 2) * this->RayLength);
  this->Ray->SetUserMatrix(rayPose);
  this->Cursor->VisibilityOn();
  this->Ray->VisibilityOn();
}

bool vgManipulator::SetHandPose(vtkMatrix4x4* world) {
  this->ShowHand(world);
  if (!this->Held || !this->View) return false;
  if (this->NeedAnchor) {
    this->Anchor();
    return false;
  }
  // Rigid follow: M_obj = M_hand * inv(M_hand_at_grab) * M_obj_at_grab, as a motion composed
  // on top of the object's own transform (M_obj = motion * M_own).
  vtkNew<vtkMatrix4x4> inverse;
  vtkMatrix4x4::Invert(this->HandAtGrab, inverse);
  vtkNew<vtkMatrix4x4> delta;
  vtkMatrix4x4::Multiply4x4(this->Hand, inverse, delta);
  vtkNew<vtkMatrix4x4> motion;
  vtkMatrix4x4::Multiply4x4(delta, this->MotionAtGrab, motion);
  this->View->SetMotion(this->Held, motion);
  return true;
}

void vgManipulator::Anchor() {
  this->HandAtGrab->DeepCopy(this->Hand);
  if (!this->View || !this->View->GetMotion(this->Held, this->MotionAtGrab)) {
    this->MotionAtGrab->Identity();
  }
  this->NeedAnchor = false;
}

namespace {
// Distance from a point to an axis-aligned box (0 inside).
double BoundsDistance(const double b[6], const double p[3]) {
  double d2 = 0;
  for (int i = 0; i < 3; ++i) {
    const double out = std::max({b[2 * i] - p[i], p[i] - b[2 * i + 1], 0.0});
    d2 += out * out;
  }
  return std::sqrt(d2);
}
}  // namespace

vtkActor* vgManipulator::FindNearest(const double p[3]) const {
  if (!this->View) return nullptr;
  const auto actors = this->View->GetPickableActors();
  if (this->OwnLocators) this->Locators->Track(nullptr, actors);  // drops removed meshes
  vtkActor* best = nullptr;
  vgPickLocators::Proximity bestNear{false, std::numeric_limits<double>::infinity()};
  for (vtkActor* a : actors) {
    if (!a->GetVisibility()) continue;
    // Geometry farther than its bounds: those far from the cursor need no locator walk.
    if (BoundsDistance(a->GetBounds(), p) > this->GrabRadius) continue;
    vgPickLocators::Proximity near;
    if (!this->Locators->Near(a, p, this->GrabRadius, near)) continue;
    // Inside beats outside; then the nearer surface wins; inside several whose surfaces are
    // all farther than the radius, the smallest (by its bounds' diagonal: the innermost).
    bool better = near.Inside != bestNear.Inside ? near.Inside : near.Distance < bestNear.Distance;
    if (best && near.Inside == bestNear.Inside && near.Distance == bestNear.Distance) {
      better = a->GetLength() < best->GetLength();
    }
    if (!best || better) {
      best = a;
      bestNear = near;
    }
  }
  return best;
}

bool vgManipulator::Press() {
  if (!this->HaveHand || this->Held) return this->Held != nullptr;
  const double p[3] = {this->Hand->GetElement(0, 3), this->Hand->GetElement(1, 3),
                       this->Hand->GetElement(2, 3)};
  this->Held = this->FindNearest(p);
  if (!this->Held) return false;
  this->Anchor();
  if (this->View) this->View->SetGrabbed(this->Held);
  return true;
}

void vgManipulator::Release() {
  this->Held = nullptr;
  this->NeedAnchor = false;
  if (this->View) this->View->SetGrabbed(nullptr);
}

void vgManipulator::Suspend() {
  if (this->Held) this->NeedAnchor = true;
}

vtkActor* vgManipulator::GetGrabbed() const { return this->Held; }

void vgManipulator::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "GrabRadius: " << this->GrabRadius << "\n";
  os << indent << "Holding: " << (this->Held ? "yes" : "no") << "\n";
}
