#pragma once
// The VTK side of a vg::scene::Scene: one actor per object (name, pose in its UserMatrix,
// colour, pickability), the camera, lights and background, and the interaction states an
// object can be in (hovered, selected, grabbed), shown by tinting it.
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <vtkObject.h>

#include "vg/scene/scene.hpp"

class vtkActor;
class vtkProp;
class vtkRenderer;

namespace vg::vtk {
// A scene that cannot be shown: a mesh file that does not parse, or has no geometry.
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
}  // namespace vg::vtk

class vgSceneView : public vtkObject {
 public:
  static vgSceneView* New();
  vtkTypeMacro(vgSceneView, vtkObject)
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // Adds the scene's actors, lights and background to `renderer` and sets its camera.
  // Throws vg::vtk::SceneError naming the object and file when a mesh cannot be read.
  void Build(const vg::scene::Scene& scene, vtkRenderer* renderer);
  // Drives an application's own scene instead: every actor already in `renderer` becomes a
  // pickable object named "actor-<n>" (its pose moved into its UserMatrix).
  void Adopt(vtkRenderer* renderer);
  void ResetCamera();  // back to the scene's camera

  const vg::scene::Scene& GetScene() const { return this->Scene; }
  vtkRenderer* GetRenderer() const;

  vtkActor* FindActor(const std::string& name) const;
  std::string NameOf(vtkProp* prop) const;  // "" when prop is not a scene object
  bool IsPickable(vtkProp* prop) const;
  std::vector<vtkActor*> GetPickableActors() const;
  std::vector<std::string> GetObjectNames() const;

  // Interaction states (nullptr: none). Each change re-tints the objects concerned.
  void SetHovered(vtkActor* actor);
  void SetSelected(vtkActor* actor);
  void SetGrabbed(vtkActor* actor);
  vtkActor* GetHovered() const { return this->Hovered; }
  vtkActor* GetSelected() const { return this->Selected; }
  vtkActor* GetGrabbed() const { return this->Grabbed; }

  // Moves labels with their objects (call after moving objects).
  void SyncLabels();

 protected:
  vgSceneView();
  ~vgSceneView() override;

 private:
  vgSceneView(const vgSceneView&) = delete;
  void operator=(const vgSceneView&) = delete;
  void Tint(vtkActor* actor);

  struct Internals;
  std::unique_ptr<Internals> Internal;
  vg::scene::Scene Scene;
  vtkActor* Hovered{nullptr};
  vtkActor* Selected{nullptr};
  vtkActor* Grabbed{nullptr};
};
