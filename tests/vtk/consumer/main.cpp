// Any VTK application: one call attaches the Vision Graph tracker style.
#include <vg/vtk/vgAttach.h>
#include <vg/vtk/vgInteractorStyleTracker.h>
#include <vtkActor.h>
#include <vtkConeSource.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include <iostream>

int main() {
  vtkNew<vtkConeSource> cone;
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(cone->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->AddRenderer(renderer);
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);

  vgInteractorStyleTracker* style = vgAttachTrackerStyle(interactor, renderer);
  if (!style || interactor->GetInteractorStyle() != style) return 1;
  style->ProcessInput();
  window->Render();
  std::cout << "attached: " << style->GetClassName() << "\n" << style->GetStatusText() << "\n";
  style->StopListening();
  return 0;
}
