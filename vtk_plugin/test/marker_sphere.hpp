#pragma once
// A white sphere lit by ambient light only: its image is a disc of one colour whose centroid the
// projection tests measure against the analytic projection of its centre.
#include <array>

#include <vtkActor.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>

namespace vg::vtk::test {

inline void AddMarkerSphere(vtkRenderer* renderer, const std::array<double, 3>& centre,
                            double radius = 0.01) {
  vtkNew<vtkSphereSource> ball;
  ball->SetCenter(centre[0], centre[1], centre[2]);
  ball->SetRadius(radius);
  ball->SetThetaResolution(48);
  ball->SetPhiResolution(48);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(ball->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(1, 1, 1);
  actor->GetProperty()->SetAmbient(1);
  actor->GetProperty()->SetDiffuse(0);
  actor->GetProperty()->SetSpecular(0);
  renderer->AddActor(actor);
}

}  // namespace vg::vtk::test
