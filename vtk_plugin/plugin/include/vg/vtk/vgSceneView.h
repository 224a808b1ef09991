#pragma once
// The VTK side of a vg::scene::Scene: one actor per object (name, pose in its UserMatrix,
// colour, pickability), the camera, lights and background, and the interaction states an
// object can be in (hovered, selected, grabbed), shown by tinting it. It can also follow an
// application's own renderer instead (Adopt): its actors are never rewritten (the plugin's
// motion is composed on top of their own transform, a tinted actor gets a property copy
// while tinted) and actors added or removed later are followed (Sync).
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <vtkObject.h>

#include "vg/scene/scene.hpp"

class vtkActor;
class vtkBillboardTextActor3D;
class vtkMatrix4x4;
class vtkProp;
class vtkRenderer;

#ifndef __VTK_WRAP__  // VTK 9.1's wrapper parser does not read C++17 nested namespaces
namespace vg::vtk {
// A scene that cannot be shown: a mesh file that does not parse, or has no geometry.
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
}  // namespace vg::vtk
#endif

class vgSceneView : public vtkObject {
 public:
  static vgSceneView* New();
  vtkTypeMacro(vgSceneView, vtkObject)
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // Adds the scene's actors, lights and background to `renderer` and sets its camera.
  // Throws vg::vtk::SceneError naming the object and file when a mesh cannot be read.
  void Build(const vg::scene::Scene& scene, vtkRenderer* renderer);
  // Drives an application's own scene instead: every vtkActor that is a view prop of
  // `renderer` (not the parts of widget representations or assemblies, not the props given
  // to Ignore) becomes an object named "actor-<n>", grabbable when the actor is pickable.
  // Nothing of the actors is changed.
  void Adopt(vtkRenderer* renderer);
  // Props of the plugin's own (cursor, ray) that Adopt and Sync leave out.
  void Ignore(vtkProp* prop);
  // An adopted view: follows the actors added to or removed from the renderer since the last
  // call. Returns true when the set of objects changed. A removed actor loses its tint and
  // its interaction states. Nothing to do for a built scene.
  bool Sync();
  // Gives every tinted actor its own property back, clears the interaction states, and gives
  // every actor the plugin did not move (motion = identity) its own transform back. Moved
  // actors keep their motion composed on top of their own transform.
  void Restore();
  void ResetCamera();  // back to the scene's camera

  const vg::scene::Scene& GetScene() const { return this->Scene; }
  vtkRenderer* GetRenderer() const;

  vtkActor* FindActor(const std::string& name) const;
  std::string NameOf(vtkProp* prop) const;  // "" when prop is not a scene object
  bool IsPickable(vtkProp* prop) const;
  bool Contains(vtkProp* prop) const;
  std::vector<vtkActor*> GetPickableActors() const;
  std::vector<std::string> GetObjectNames() const;

  // Interaction states (nullptr: none). Each change re-tints the objects concerned.
  void SetHovered(vtkActor* actor);
  void SetSelected(vtkActor* actor);
  void SetGrabbed(vtkActor* actor);
  vtkActor* GetHovered() const { return this->Hovered; }
  vtkActor* GetSelected() const { return this->Selected; }
  vtkActor* GetGrabbed() const { return this->Grabbed; }

  // The plugin's motion of an object, in the world (identity until moved): the actor's
  // matrix is Motion * (its own UserTransform) * (its Position, Orientation, Scale, Origin).
  // GetMotion returns false when `actor` is not an object. SetMotion installs, on the first
  // move, a UserTransform that concatenates the actor's own UserTransform (kept, live) and
  // the motion; the actor's Position, Orientation, Scale, Origin and its own UserMatrix are
  // never written. If the application sets another UserMatrix/UserTransform later, the
  // motion starts again from identity on top of it.
  bool GetMotion(vtkActor* actor, vtkMatrix4x4* motion) const;
  void SetMotion(vtkActor* actor, vtkMatrix4x4* motion);

  // Moves labels with their objects (call after moving objects).
  void SyncLabels();
  // The label of a scene object (its "label" key), or nullptr. White on the object's colour,
  // dark while it is hovered, held or selected (lighter tints).
  vtkBillboardTextActor3D* GetLabel(vtkActor* actor) const;

 protected:
  vgSceneView();
  ~vgSceneView() override;

 private:
  vgSceneView(const vgSceneView&) = delete;
  void operator=(const vgSceneView&) = delete;
  void Tint(vtkActor* actor);
  void AdoptNew();

  struct Internals;
  std::unique_ptr<Internals> Internal;
  vg::scene::Scene Scene;
  vtkActor* Hovered{nullptr};
  vtkActor* Selected{nullptr};
  vtkActor* Grabbed{nullptr};
};
