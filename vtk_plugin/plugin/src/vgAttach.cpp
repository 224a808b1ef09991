#include "vg/vtk/vgAttach.h"

#include <cstdlib>
#include <string>

#include <vtkNew.h>
#include <vtkOutputWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include "vg/vtk/vgInteractorStyleTracker.h"

namespace {
int DomainFromEnvironment() {
  for (const char* name : {"VG_DOMAIN", "VG_TEST_DOMAIN"}) {
    if (const char* v = std::getenv(name)) {
      try {
        return std::stoi(v);
      } catch (const std::exception&) {
        vtkOutputWindowDisplayErrorText((std::string(name) + " is not a number").c_str());
      }
    }
  }
  return 0;
}
}  // namespace

vgInteractorStyleTracker* vgAttachTrackerStyle(vtkRenderWindowInteractor* interactor,
                                               vtkRenderer* renderer, const char* interactionJson,
                                               int domain, int timerIntervalMs) {
  if (!interactor || !renderer) {
    vtkOutputWindowDisplayErrorText(
        "vgAttachTrackerStyle: the interactor and the renderer "
        "must not be null");
    return nullptr;
  }
  // Everything that can fail comes before the application is touched.
  vtkNew<vgInteractorStyleTracker> style;
  if (interactionJson && !style->LoadInteractionFile(interactionJson)) return nullptr;
  if (!style->StartListening(domain >= 0 ? domain : DomainFromEnvironment())) return nullptr;
  if (!style->AttachTo(interactor, renderer, timerIntervalMs)) {
    style->StopListening();
    return nullptr;
  }
  return style;  // the interactor's observer holds it now
}

void vgDetachTrackerStyle(vgInteractorStyleTracker* style) {
  if (style) style->Detach();
}
