#include "vg/vtk/vgSceneView.h"

#include <algorithm>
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
#include <vtkMatrixToLinearTransform.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPlaneSource.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPropCollection.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkTextProperty.h>
#include <vtkTransform.h>

#include "vg/vtk/vgTrackerMath.h"
#include "vgMeshReader.h"

vtkStandardNewMacro(vgSceneView)

namespace {

struct Entry {
  std::string name;
  vtkSmartPointer<vtkActor> actor;
  bool pickable{true};
  vtkSmartPointer<vtkBillboardTextActor3D> label;
  double label_offset[3]{0, 0, 0};
  // While tinted: the actor shows `own`, a copy of its property `app` (given back after).
  vtkSmartPointer<vtkProperty> own;
  vtkSmartPointer<vtkProperty> app;
  // Once moved: the actor's UserTransform is `composed` = motion * (its own transform).
  vtkSmartPointer<vtkTransform> motion;
  vtkSmartPointer<vtkTransform> composed;
  vtkSmartPointer<vtkLinearTransform> appTransform;
  vtkSmartPointer<vtkMatrix4x4> appMatrix;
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
  std::vector<vtkProp*> ignored;
  bool adopted{false};
  vtkMTimeType propsSeen{0};
  int adoptedCount{0};

  Entry* find(vtkProp* p) {
    const auto it = index.find(p);
    return it == index.end() ? nullptr : &entries[it->second];
  }
  const Entry* find(vtkProp* p) const {
    const auto it = index.find(p);
    return it == index.end() ? nullptr : &entries[it->second];
  }
  void reindex() {
    index.clear();
    for (std::size_t i = 0; i < entries.size(); ++i) index[entries[i].actor] = i;
  }
  bool isIgnored(vtkProp* p) const {
    return std::find(ignored.begin(), ignored.end(), p) != ignored.end();
  }
};

vgSceneView::vgSceneView() : Internal(std::make_unique<Internals>()) {}
vgSceneView::~vgSceneView() = default;

namespace {

// The actor (and label) of one scene object.
Entry EntryOf(const vg::scene::Object& o) {
  Entry e;
  e.name = o.name;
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
  this->Restore();
  this->Internal->renderer = renderer;
  this->Internal->entries.clear();
  this->Internal->index.clear();
  this->Internal->adopted = true;
  this->Internal->adoptedCount = 0;
  this->Scene = vg::scene::Scene{};
  this->Scene.name = "application scene";
  this->AdoptNew();
  this->Internal->propsSeen = renderer ? renderer->GetViewProps()->GetMTime() : 0;
}

void vgSceneView::Ignore(vtkProp* prop) {
  if (!prop || this->Internal->isIgnored(prop)) return;
  this->Internal->ignored.push_back(prop);
  for (std::size_t i = 0; i < this->Internal->entries.size(); ++i) {
    if (this->Internal->entries[i].actor.Get() != prop) continue;
    this->Internal->entries.erase(this->Internal->entries.begin() + static_cast<long>(i));
    this->Internal->reindex();
    break;
  }
}

// The view props of the renderer that are actors of the application and not objects yet.
void vgSceneView::AdoptNew() {
  auto& in = *this->Internal;
  if (!in.renderer) return;
  vtkPropCollection* props = in.renderer->GetViewProps();
  vtkCollectionSimpleIterator it;
  props->InitTraversal(it);
  while (vtkProp* prop = props->GetNextProp(it)) {
    vtkActor* actor = vtkActor::SafeDownCast(prop);
    if (!actor || in.isIgnored(actor) || in.find(actor)) continue;
    Entry e;
    e.name = "actor-" + std::to_string(in.adoptedCount++);
    e.actor = actor;
    in.index[actor] = in.entries.size();
    in.entries.push_back(std::move(e));
  }
}

bool vgSceneView::Sync() {
  auto& in = *this->Internal;
  if (!in.adopted || !in.renderer) return false;
  vtkPropCollection* props = in.renderer->GetViewProps();
  if (props->GetMTime() == in.propsSeen) return false;
  in.propsSeen = props->GetMTime();
  const std::size_t before = in.entries.size();
  std::vector<Entry> kept;
  for (auto& e : in.entries) {
    if (props->IsItemPresent(e.actor)) {
      kept.push_back(std::move(e));
      continue;
    }
    for (vtkActor** slot : {&this->Hovered, &this->Selected, &this->Grabbed}) {
      if (*slot == e.actor) *slot = nullptr;
    }
    if (e.own && e.actor->GetProperty() == e.own) e.actor->SetProperty(e.app);
  }
  const bool removed = kept.size() != before;
  in.entries = std::move(kept);
  in.reindex();
  const std::size_t known = in.entries.size();
  this->AdoptNew();
  return removed || in.entries.size() != known;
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

vtkBillboardTextActor3D* vgSceneView::GetLabel(vtkActor* actor) const {
  const Entry* e = this->Internal->find(actor);
  return e ? e->label.Get() : nullptr;
}

std::string vgSceneView::NameOf(vtkProp* prop) const {
  const Entry* e = this->Internal->find(prop);
  return e ? e->name : std::string();
}

bool vgSceneView::IsPickable(vtkProp* prop) const {
  const Entry* e = this->Internal->find(prop);
  return e && e->pickable && e->actor->GetPickable();
}

bool vgSceneView::Contains(vtkProp* prop) const { return this->Internal->find(prop) != nullptr; }

std::vector<vtkActor*> vgSceneView::GetPickableActors() const {
  std::vector<vtkActor*> out;
  for (const auto& e : this->Internal->entries) {
    if (e.pickable && e.actor->GetPickable()) out.push_back(e.actor);
  }
  return out;
}

bool vgSceneView::GetMotion(vtkActor* actor, vtkMatrix4x4* motion) const {
  const Entry* e = this->Internal->find(actor);
  if (!e) return false;
  if (e->composed && actor->GetUserTransform() == e->composed.Get()) {
    motion->DeepCopy(e->motion->GetMatrix());
  } else {
    motion->Identity();
  }
  return true;
}

void vgSceneView::SetMotion(vtkActor* actor, vtkMatrix4x4* motion) {
  Entry* e = this->Internal->find(actor);
  if (!e) return;
  if (!e->composed || actor->GetUserTransform() != e->composed.Get()) {
    // The actor's own transform (or UserMatrix, through VTK's wrapper) stays live inside.
    e->appTransform = actor->GetUserTransform();
    auto* wrapper = vtkMatrixToLinearTransform::SafeDownCast(actor->GetUserTransform());
    e->appMatrix =
        wrapper && wrapper->GetInput() == actor->GetUserMatrix() ? actor->GetUserMatrix() : nullptr;
    e->motion = vtkSmartPointer<vtkTransform>::New();
    e->composed = vtkSmartPointer<vtkTransform>::New();
    e->composed->PostMultiply();
    if (e->appTransform) e->composed->Concatenate(e->appTransform);
    e->composed->Concatenate(e->motion);
    actor->SetUserTransform(e->composed);
  }
  e->motion->SetMatrix(motion);
  actor->Modified();
}

std::vector<std::string> vgSceneView::GetObjectNames() const {
  std::vector<std::string> out;
  for (const auto& e : this->Internal->entries) out.push_back(e.name);
  return out;
}

namespace {
// The actor shows its own property again (unless the application replaced it meanwhile).
// A label is white on the object's own colour and dark on the lighter tints, where white
// would not read.
void SetLabelDark(Entry& e, bool dark) {
  if (!e.label) return;
  const double v = dark ? 0.08 : 1.0;
  e.label->GetTextProperty()->SetColor(v, v, v);
}

void Untint(Entry& e) {
  if (e.own && e.actor->GetProperty() == e.own.Get()) e.actor->SetProperty(e.app);
  e.own = nullptr;
  e.app = nullptr;
  SetLabelDark(e, false);
}
}  // namespace

void vgSceneView::Tint(vtkActor* actor) {
  Entry* e = this->Internal->find(actor);
  if (!e) return;
  const bool lighter = actor == this->Hovered || actor == this->Grabbed;
  const bool selected = actor == this->Selected;
  if (!lighter && !selected) {
    Untint(*e);
    return;
  }
  // A copy: other actors sharing the property keep their look.
  if (!e->own || actor->GetProperty() != e->own.Get()) {
    e->app = actor->GetProperty();
    e->own = vtkSmartPointer<vtkProperty>::New();
    actor->SetProperty(e->own);
  }
  e->own->DeepCopy(e->app);
  double c[3];
  e->app->GetColor(c);
  if (lighter) {
    for (double& x : c) x = 0.55 * x + 0.45;  // lighter while under the cursor or held
  }
  e->own->SetColor(c);
  if (selected) {
    e->own->SetAmbient(0.6);
    e->own->SetAmbientColor(1.0, 0.9, 0.2);  // a yellow glow marks the selection
  }
  SetLabelDark(*e, true);
}

void vgSceneView::Restore() {
  for (auto& e : this->Internal->entries) {
    Untint(e);
    if (!e.composed || e.actor->GetUserTransform() != e.composed.Get()) continue;
    if (!e.motion->GetMatrix()->IsIdentity()) continue;
    if (e.appMatrix) {
      e.actor->SetUserMatrix(e.appMatrix);
    } else {
      e.actor->SetUserTransform(e.appTransform);
    }
    e.composed = nullptr;
  }
  this->Hovered = nullptr;
  this->Selected = nullptr;
  this->Grabbed = nullptr;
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
    e.actor->GetMatrix()->MultiplyPoint(local, world);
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
