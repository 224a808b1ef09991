#pragma once
// Head tracking for fish-tank VR: the tracked head (eye) position drives an off-axis
// projection through the physical workbench screen, given by its corners in the world
// (vtkCamera's UseOffAxisProjection with ScreenBottomLeft/BottomRight/TopRight), in mono or
// in one of vtkRenderWindow's stereo types (the interaction's `stereo`: the eyes sit
// eye_separation_m apart along the screen's horizontal). The application's camera keeps its
// position, focal point, view up and view angle: the screen and eyes are set in the view
// coordinates of the camera as it was when tracking started, so moving the camera later moves
// the scene behind the screen. RestoreCamera gives the application its camera (off-axis off,
// eye settings) and the window its stereo settings back exactly.
#include <array>

#include <vtkMatrix4x4.h>
#include <vtkNew.h>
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
  // The stereo mode and eye separation; applied at the next Update.
  void SetStereo(const vg::scene::Stereo& stereo);
  void SetRenderer(vtkRenderer* renderer);
  // A tracked head position (camera frame): the eyes move, the screen stays. The viewpoint
  // (between the eyes, in the world) is then ViewpointOf.
  void Update(const std::array<double, 3>& positionCam);
  // The camera and the window's stereo settings as they were before the first Update changed
  // them (nothing when Update never ran).
  void RestoreCamera();
  // The screen corners in the world: bottom-left, bottom-right, top-right.
  std::array<std::array<double, 3>, 3> GetScreenCorners() const;
  // Where the scene is seen from: the eye under off-axis projection, else the camera position.
  static std::array<double, 3> ViewpointOf(vtkRenderer* renderer);
  // True while the configured stereo mode renders (false in mono, and when the window cannot
  // show it: crystal eyes on a window without a stereo visual renders mono, with a warning).
  bool IsStereoActive() const { return this->StereoActive; }

  // vtkCamera (9.1) moves each eye of an off-axis projection by EyeSeparation / 20 (its
  // "eye separation correction factor" of 10), times the camera's distance when that is
  // under 1: the camera's EyeSeparation is this times the physical one (over that distance).
  static constexpr double kCameraEyeSeparationScale = 10.0;

 protected:
  vgHeadTracker();
  ~vgHeadTracker() override;

 private:
  vgHeadTracker(const vgHeadTracker&) = delete;
  void operator=(const vgHeadTracker&) = delete;
  void ApplyStereo();
  void EyeMatrix(const double eye[3], vtkMatrix4x4* out) const;
  vg::scene::WorkbenchScreen Screen;
  vg::scene::TrackerToWorld TrackerToWorld;
  vg::scene::Stereo Stereo;
  vtkSmartPointer<vtkRenderer> Renderer;
  vtkSmartPointer<vtkCamera> Saved;
  vtkNew<vtkMatrix4x4> Anchor;  // the camera's view transform when head tracking started
  // The window's stereo settings before the first Update.
  int SavedStereoRender{0};
  int SavedStereoType{0};
  bool StereoActive{false};
  bool StereoApplied{false};
};
