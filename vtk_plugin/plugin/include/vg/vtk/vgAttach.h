#pragma once
// One call for any VTK application: attach the Vision Graph tracker input beside the
// application's own interactor style, and one to take it away again.
//
//   #include <vg/vtk/vgAttach.h>
//   auto* tracker = vgAttachTrackerStyle(interactor, renderer);  // defaults, domain from env
//   vgAttachTrackerStyle(interactor, renderer, "interaction.json", 7);
//   vgDetachTrackerStyle(tracker);                                 // everything as before
//
// The application's style, widgets and observers keep working: the tracker's 6-DOF mouse
// raises VTK 3-D events on the interactor (Move3DEvent, Select3DEvent), which VTK's widgets
// take first; what they leave grabs the pickable actors of `renderer` (those added later
// too). Nothing of the actors is rewritten. docs/vtk.md, "Use it from any VTK application".
class vgInteractorStyleTracker;
class vtkRenderer;
class vtkRenderWindowInteractor;

// interactionJson: a file with the "interaction" block of the scene format (nullptr or "":
// defaults). domain < 0: VG_DOMAIN, else VG_TEST_DOMAIN, else 0. Returns the tracker style
// (vgInteractorStyleTracker::AttachTo: kept alive by the interactor, not its interactor
// style), or nullptr when the configuration, DDS or the arguments are unusable: the error is
// reported through vtkErrorMacro and the application is left exactly as it was.
// It calls vgInteractorStyleTracker::Attach (Python: vgvtk.vgInteractorStyleTracker.Attach).
vgInteractorStyleTracker* vgAttachTrackerStyle(vtkRenderWindowInteractor* interactor,
                                               vtkRenderer* renderer,
                                               const char* interactionJson = nullptr,
                                               int domain = -1, int timerIntervalMs = 10);
// vgInteractorStyleTracker::Detach: observers, timer and the plugin's props removed, tinted
// actors' own properties given back, the DDS subscription closed. The style is released (do
// not use the pointer afterwards unless the application holds its own reference).
void vgDetachTrackerStyle(vgInteractorStyleTracker* style);
