#include "vg/vtk/vgAttach.h"

#include "vg/vtk/vgInteractorStyleTracker.h"

vgInteractorStyleTracker* vgAttachTrackerStyle(vtkRenderWindowInteractor* interactor,
                                               vtkRenderer* renderer, const char* interactionJson,
                                               int domain, int timerIntervalMs) {
  return vgInteractorStyleTracker::Attach(interactor, renderer, interactionJson, domain,
                                          timerIntervalMs);
}

void vgDetachTrackerStyle(vgInteractorStyleTracker* style) {
  if (style) style->Detach();
}
