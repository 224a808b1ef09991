// Laser picks through cell locators: the same answers as the picker testing every cell, and a
// locator rebuilt when (and only when) its mesh changes.
#include <array>
#include <vector>

#include <gtest/gtest.h>
#include <vtkActor.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>

#include "vg/vtk/vgLaserSelector.h"
#include "vg/vtk/vgPickLocators.h"
#include "vg/vtk/vgSceneView.h"

namespace {

struct PickRig {
  PickRig() {
    sphere->SetThetaResolution(120);
    sphere->SetPhiResolution(120);
    sphere->SetRadius(0.3);
    sphere->Update();
    mesh->DeepCopy(sphere->GetOutput());  // a mesh the test may change
    mapper->SetInputData(mesh);
    actor->SetMapper(mapper);
    renderer->AddActor(actor);
    window->SetOffScreenRendering(1);
    window->SetSize(400, 300);
    window->AddRenderer(renderer);
    renderer->ResetCamera();
    window->Render();
    view->Adopt(renderer);
  }
  vtkNew<vtkSphereSource> sphere;
  vtkNew<vtkPolyData> mesh;
  vtkNew<vtkPolyDataMapper> mapper;
  vtkNew<vtkActor> actor;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderWindow> window;
  vtkNew<vgSceneView> view;
};

std::vector<bool> HitsAlongTheMiddleRow(vgLaserSelector* selector) {
  std::vector<bool> hits;
  for (double x = 0; x < 400; x += 10) hits.push_back(selector->PickAt(x, 150) != nullptr);
  return hits;
}

TEST(PickLocators, PicksAsTheFullTestDoesAndRebuildOnlyWhenTheMeshChanges) {
  PickRig rig;
  vtkNew<vgLaserSelector> plain;
  plain->GetPickLocators()->SetMinimumCells(VTK_ID_MAX);
  plain->SetSceneView(rig.view);
  plain->AddToRenderer(rig.renderer);
  vtkNew<vgLaserSelector> located;
  located->SetSceneView(rig.view);
  located->AddToRenderer(rig.renderer);
  ASSERT_EQ(located->GetPickLocators()->GetNumberOfLocators(), 1u);  // 28,560 triangles
  EXPECT_EQ(plain->GetPickLocators()->GetNumberOfLocators(), 0u);

  const auto before = HitsAlongTheMiddleRow(located);
  EXPECT_EQ(before, HitsAlongTheMiddleRow(plain));
  int hits = 0;
  for (bool h : before) hits += h;
  EXPECT_GT(hits, 5);
  EXPECT_LT(hits, static_cast<int>(before.size()));  // the row also passes beside the sphere
  EXPECT_EQ(located->GetPickLocators()->GetBuildCount(), 1);  // picks do not rebuild it

  // The mesh moves 0.25 m to the right: the locator follows it, the picks too.
  vtkPoints* points = rig.mesh->GetPoints();
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i) {
    std::array<double, 3> p;
    points->GetPoint(i, p.data());
    points->SetPoint(i, p[0] + 0.25, p[1], p[2]);
  }
  points->Modified();
  rig.mesh->Modified();
  const auto after = HitsAlongTheMiddleRow(located);
  EXPECT_EQ(located->GetPickLocators()->GetBuildCount(), 2);
  EXPECT_EQ(after, HitsAlongTheMiddleRow(plain));
  EXPECT_NE(after, before);
}

}  // namespace
