#pragma once
// Head tracking for fish-tank VR: the tracked head (eye) position drives an off-axis
// projection through the physical workbench screen, given by its corners in the world
// (vtkCamera's UseOffAxisProjection with ScreenBottomLeft/BottomRight/TopRight).
#include <array>

#include <vtkObject.h>
#include <vtkSmartPointer.h>

#include "vg/scene/scene.hpp"

class vtkCamera;
class vtkRenderer;

class vgHeadTracker : public vtkObject {
 public:
  static vgHeadTracker* New();
  vtkTypeMacro(vgHeadTracker, vtkObject)
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void Configure(const vg::scene::WorkbenchScreen& screen,
                 const vg::scene::TrackerToWorld& trackerToWorld);
  void SetRenderer(vtkRenderer* renderer);
  // A tracked head position (camera frame): the eye moves, the screen stays. The viewpoint
  // is then vtkCamera::GetEyePosition (see ViewpointOf).
  void Update(const std::array<double, 3>& positionCam);
  // The camera as it was before the first Update changed it (nothing when Update never ran).
  void RestoreCamera();
  // The screen corners in the world: bottom-left, bottom-right, top-right.
  std::array<std::array<double, 3>, 3> GetScreenCorners() const;
  // Where the scene is seen from: the eye under off-axis projection, else the camera position.
  static std::array<double, 3> ViewpointOf(vtkRenderer* renderer);

 protected:
  vgHeadTracker();
  ~vgHeadTracker() override;

 private:
  vgHeadTracker(const vgHeadTracker&) = delete;
  void operator=(const vgHeadTracker&) = delete;
  vg::scene::WorkbenchScreen Screen;
  vg::scene::TrackerToWorld TrackerToWorld;
  vtkSmartPointer<vtkRenderer> Renderer;
  vtkSmartPointer<vtkCamera> Saved;
};
