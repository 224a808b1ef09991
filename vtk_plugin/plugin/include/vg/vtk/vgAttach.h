#pragma once
// One call for any VTK application: attach the Vision Graph tracker style to an interactor.
//
//   #include <vg/vtk/vgAttach.h>
//   vgAttachTrackerStyle(interactor, renderer);              // defaults, DDS domain from env
//   vgAttachTrackerStyle(interactor, renderer, "interaction.json", 7);
//
// The style drives the actors already in `renderer` (all pickable ones can be grabbed and
// selected), subscribes to the tracker topics on DDS and drains them on an interactor timer.
class vgInteractorStyleTracker;
class vtkRenderer;
class vtkRenderWindowInteractor;

// interactionJson: a file with the "interaction" block of the scene format (nullptr:
// defaults). domain < 0: VG_DOMAIN, else VG_TEST_DOMAIN, else 0. Returns the style (owned by
// the interactor), or nullptr when the configuration or DDS cannot be set up (the error is
// reported through vtkErrorMacro).
vgInteractorStyleTracker* vgAttachTrackerStyle(vtkRenderWindowInteractor* interactor,
                                               vtkRenderer* renderer,
                                               const char* interactionJson = nullptr,
                                               int domain = -1, int timerIntervalMs = 10);
