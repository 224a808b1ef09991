#include "vg/vtk/vgSceneView.h"

#include <map>

#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCamera.h>
#include <vtkConeSource.h>
#include <vtkCubeSource.h>
#include <vtkCylinderSource.h>
#include <vtkLight.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPlaneSource.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkTextProperty.h>

#include "vg/vtk/vgTrackerMath.h"
#include "vgMeshReader.h"

vtkStandardNewMacro(vgSceneView)

namespace {

struct Entry {
  std::string name;
  vtkSmartPointer<vtkActor> actor;
  vg::scene::Rgb color;
  bool pickable{true};
  vtkSmartPointer<vtkBillboardTextActor3D> label;
  double label_offset[3]{0, 0, 0};
};

vtkSmartPointer<vtkPolyData> Geometry(const vg::scene::Object& o) {
  using vg::scene::Shape;
  switch (o.shape) {
    case Shape::Cube: {
      vtkNew<vtkCubeSource> s;
      s->SetXLength(o.size_m[0]);
      s->SetYLength(o.size_m[1]);
      s->SetZLength(o.size_m[2]);
      s->Update();
      return s->GetOutput();
    }
    case Shape::Sphere: {
      vtkNew<vtkSphereSource> s;
      s->SetRadius(o.radius_m);
      s->SetThetaResolution(32);
      s->SetPhiResolution(24);
      s->Update();
      return s->GetOutput();
    }
    case Shape::Cylinder: {
      vtkNew<vtkCylinderSource> s;  // axis along y
      s->SetRadius(o.radius_m);
      s->SetHeight(o.height_m);
      s->SetResolution(32);
      s->Update();
      return s->GetOutput();
    }
    case Shape::Cone: {
      vtkNew<vtkConeSource> s;
      s->SetRadius(o.radius_m);
      s->SetHeight(o.height_m);
      s->SetDirection(0, 1, 0);
      s->SetResolution(32);
      s->Update();
      return s->GetOutput();
    }
    case Shape::Plane: {
      vtkNew<vtkPlaneSource> s;
      s->SetOrigin(-o.size_m[0] / 2, -o.size_m[1] / 2, 0);
      s->SetPoint1(o.size_m[0] / 2, -o.size_m[1] / 2, 0);
      s->SetPoint2(-o.size_m[0] / 2, o.size_m[1] / 2, 0);
      s->Update();
      return s->GetOutput();
    }
    case Shape::Mesh:
      try {
        return vg::vtk::ReadMesh(o.mesh);
      } catch (const vg::vtk::SceneError& e) {
        throw vg::vtk::SceneError("object \"" + o.name + "\": " + e.what());
      }
  }
  return nullptr;
}

}  // namespace

struct vgSceneView::Internals {
  vtkSmartPointer<vtkRenderer> renderer;
  std::vector<Entry> entries;
  std::map<vtkProp*, std::size_t> index;

  const Entry* find(vtkProp* p) const {
    const auto it = index.find(p);
    return it == index.end() ? nullptr : &entries[it->second];
  }
};

vgSceneView::vgSceneView() : Internal(std::make_unique<Internals>()) {}
vgSceneView::~vgSceneView() = default;

namespace {

// The actor (and label) of one scene object.
Entry EntryOf(const vg::scene::Object& o) {
  Entry e;
  e.name = o.name;
  e.color = o.color;
  e.pickable = o.pickable;
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(Geometry(o));
  e.actor = vtkSmartPointer<vtkActor>::New();
  e.actor->SetMapper(mapper);
  e.actor->GetProperty()->SetColor(o.color[0], o.color[1], o.color[2]);
  e.actor->GetProperty()->SetOpacity(o.opacity);
  e.actor->GetProperty()->SetSpecular(0.2);
  e.actor->SetPickable(o.pickable);
  vtkNew<vtkMatrix4x4> pose;
  vg::vtk::PlacementMatrix(o.placement, pose);
  e.actor->SetUserMatrix(pose);
  if (!o.label.empty()) {
    e.label = vtkSmartPointer<vtkBillboardTextActor3D>::New();
    e.label->SetInput(o.label.c_str());
    e.label->GetTextProperty()->SetFontSize(18);
    e.label->GetTextProperty()->SetJustificationToCentered();
    e.label->GetTextProperty()->SetVerticalJustificationToCentered();
    e.label->GetTextProperty()->SetColor(1, 1, 1);
    e.label->SetPickable(false);
    e.label_offset[2] = o.shape == vg::scene::Shape::Cube ? o.size_m[2] / 2 + 0.01 : 0.0;
  }
  return e;
}

void SetBackground(const vg::scene::Scene& scene, vtkRenderer* renderer) {
  auto bottom = scene.background;
  renderer->SetBackground(bottom.data());
  if (scene.background_top) {
    auto top = *scene.background_top;
    renderer->GradientBackgroundOn();
    renderer->SetBackground2(top.data());
  }
}

// The scene's lights replace VTK's automatic light, when it has any.
void SetLights(const vg::scene::Scene& scene, vtkRenderer* renderer) {
  if (scene.lights.empty()) return;
  renderer->AutomaticLightCreationOff();
  renderer->RemoveAllLights();
  for (const auto& l : scene.lights) {
    vtkNew<vtkLight> light;
    if (l.kind == vg::scene::LightKind::Headlight) {
      light->SetLightTypeToHeadlight();
    } else {
      light->SetLightTypeToSceneLight();
      auto position = l.position_m;
      auto focal = l.focal_point_m;
      light->SetPosition(position.data());
      light->SetFocalPoint(focal.data());
    }
    auto colour = l.color;
    light->SetColor(colour.data());
    light->SetIntensity(l.intensity);
    renderer->AddLight(light);
  }
}

}  // namespace

void vgSceneView::Build(const vg::scene::Scene& scene, vtkRenderer* renderer) {
  this->Scene = scene;
  this->Internal->renderer = renderer;
  this->Internal->entries.clear();
  this->Internal->index.clear();
  std::vector<Entry> entries;
  for (const auto& o : scene.objects) entries.push_back(EntryOf(o));
  for (auto& e : entries) {
    renderer->AddActor(e.actor);
    if (e.label) renderer->AddActor(e.label);
    this->Internal->index[e.actor] = this->Internal->entries.size();
    this->Internal->entries.push_back(std::move(e));
  }
  SetBackground(scene, renderer);
  SetLights(scene, renderer);
  this->SyncLabels();
  this->ResetCamera();
}

void vgSceneView::Adopt(vtkRenderer* renderer) {
  this->Internal->renderer = renderer;
  this->Internal->entries.clear();
  this->Internal->index.clear();
  this->Scene = vg::scene::Scene{};
  this->Scene.name = "application scene";
  vtkActorCollection* actors = renderer->GetActors();
  actors->InitTraversal();
  int n = 0;
  while (vtkActor* actor = actors->GetNextActor()) {
    Entry e;
    e.name = "actor-" + std::to_string(n++);
    e.actor = actor;
    actor->GetProperty()->GetColor(e.color.data());
    e.pickable = actor->GetPickable() != 0;
    // The rigid follow composes on the UserMatrix: fold the actor's own pose into it.
    vtkNew<vtkMatrix4x4> pose;
    pose->DeepCopy(actor->GetMatrix());
    actor->SetPosition(0, 0, 0);
    actor->SetOrientation(0, 0, 0);
    actor->SetScale(1, 1, 1);
    actor->SetOrigin(0, 0, 0);
    actor->SetUserMatrix(pose);
    this->Internal->index[actor] = this->Internal->entries.size();
    this->Internal->entries.push_back(std::move(e));
  }
}

void vgSceneView::ResetCamera() {
  if (!this->Internal->renderer) return;
  vtkCamera* camera = this->Internal->renderer->GetActiveCamera();
  const auto& c = this->Scene.camera;
  camera->SetUseOffAxisProjection(false);
  auto position = c.position_m;
  auto focal = c.focal_point_m;
  auto up = c.view_up;
  camera->SetPosition(position.data());
  camera->SetFocalPoint(focal.data());
  camera->SetViewUp(up.data());
  camera->SetViewAngle(c.view_angle_deg);
  this->Internal->renderer->ResetCameraClippingRange();
}

vtkRenderer* vgSceneView::GetRenderer() const { return this->Internal->renderer; }

vtkActor* vgSceneView::FindActor(const std::string& name) const {
  for (const auto& e : this->Internal->entries) {
    if (e.name == name) return e.actor;
  }
  return nullptr;
}

std::string vgSceneView::NameOf(vtkProp* prop) const {
  const Entry* e = this->Internal->find(prop);
  return e ? e->name : std::string();
}

bool vgSceneView::IsPickable(vtkProp* prop) const {
  const Entry* e = this->Internal->find(prop);
  return e && e->pickable;
}

std::vector<vtkActor*> vgSceneView::GetPickableActors() const {
  std::vector<vtkActor*> out;
  for (const auto& e : this->Internal->entries) {
    if (e.pickable) out.push_back(e.actor);
  }
  return out;
}

std::vector<std::string> vgSceneView::GetObjectNames() const {
  std::vector<std::string> out;
  for (const auto& e : this->Internal->entries) out.push_back(e.name);
  return out;
}

void vgSceneView::Tint(vtkActor* actor) {
  const Entry* e = this->Internal->find(actor);
  if (!e) return;
  vtkProperty* p = actor->GetProperty();
  auto c = e->color;
  if (actor == this->Hovered || actor == this->Grabbed) {
    for (double& x : c) x = 0.55 * x + 0.45;  // lighter while under the cursor or held
  }
  p->SetColor(c.data());
  if (actor == this->Selected) {
    p->SetAmbient(0.6);
    p->SetAmbientColor(1.0, 0.9, 0.2);  // a yellow glow marks the selection
  } else {
    p->SetAmbient(0.0);
    p->SetAmbientColor(1, 1, 1);
  }
}

namespace {
template <class F>
void Change(vtkActor*& slot, vtkActor* value, F tint) {
  if (slot == value) return;
  vtkActor* old = slot;
  slot = value;
  if (old) tint(old);
  if (value) tint(value);
}
}  // namespace

void vgSceneView::SetHovered(vtkActor* a) {
  Change(this->Hovered, a, [this](vtkActor* x) { this->Tint(x); });
}
void vgSceneView::SetSelected(vtkActor* a) {
  Change(this->Selected, a, [this](vtkActor* x) { this->Tint(x); });
}
void vgSceneView::SetGrabbed(vtkActor* a) {
  Change(this->Grabbed, a, [this](vtkActor* x) { this->Tint(x); });
}

void vgSceneView::SyncLabels() {
  for (auto& e : this->Internal->entries) {
    if (!e.label) continue;
    double local[4] = {e.label_offset[0], e.label_offset[1], e.label_offset[2], 1.0};
    double world[4];
    e.actor->GetUserMatrix()->MultiplyPoint(local, world);
    e.label->SetPosition(world);
  }
}

void vgSceneView::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Scene: " << this->Scene.name << "\n";
  os << indent << "Objects: " << this->Internal->entries.size() << "\n";
  os << indent << "Hovered: " << this->NameOf(this->Hovered) << "\n";
  os << indent << "Selected: " << this->NameOf(this->Selected) << "\n";
  os << indent << "Grabbed: " << this->NameOf(this->Grabbed) << "\n";
}
