#include "vg/vtk/vgAttach.h"

#include <cstdlib>
#include <string>

#include <vtkNew.h>
#include <vtkOutputWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include "vg/vtk/vgInteractorStyleTracker.h"
#include "vg/vtk/vgSceneView.h"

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
  if (!interactor || !renderer) return nullptr;
  vtkNew<vgSceneView> view;
  view->Adopt(renderer);
  vtkNew<vgInteractorStyleTracker> style;
  if (interactionJson && !style->LoadInteractionFile(interactionJson)) return nullptr;
  style->SetSceneView(view);
  interactor->SetInteractorStyle(style);
  if (!style->StartListening(domain >= 0 ? domain : DomainFromEnvironment())) return nullptr;
  style->StartInputTimer(timerIntervalMs);
  return style;
}
