// The 6-DOF grab finds geometry, not bounding boxes: a cursor in the hole of a torus or the
// empty corner of an L (inside their bounds, far from their surface) grabs nothing; one near
// the surface, or inside a closed one, grabs; the nearest object wins; the actor's matrix
// (scale, position) and mesh changes are followed.
#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>
#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkLinearExtrusionFilter.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkParametricFunctionSource.h>
#include <vtkParametricTorus.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTriangleFilter.h>

#include "vg/vtk/vgManipulator.h"
#include "vg/vtk/vgPickLocators.h"
#include "vg/vtk/vgSceneView.h"

namespace {

struct GrabRig {
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderWindow> window;
  vtkNew<vgSceneView> view;
  vtkNew<vgManipulator> manipulator;

  vtkActor* Add(vtkPolyData* mesh) {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(mesh);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    renderer->AddActor(actor);
    return actor;
  }
  void Start() {
    window->SetOffScreenRendering(1);
    window->SetSize(200, 150);
    window->AddRenderer(renderer);
    renderer->ResetCamera();
    window->Render();
    view->Adopt(renderer);
    manipulator->SetSceneView(view);
    manipulator->SetGrabRadius(0.03);
  }
  vtkActor* At(double x, double y, double z) {
    const double p[3] = {x, y, z};
    return manipulator->FindNearest(p);
  }
  // Press with the hand at (x, y, z); returns what was grabbed and releases it.
  vtkActor* PressAt(double x, double y, double z) {
    vtkNew<vtkMatrix4x4> hand;
    hand->SetElement(0, 3, x);
    hand->SetElement(1, 3, y);
    hand->SetElement(2, 3, z);
    manipulator->ShowHand(hand);
    manipulator->Press();
    vtkActor* grabbed = manipulator->GetGrabbed();
    manipulator->Release();
    return grabbed;
  }
};

// A torus around z: ring radius 0.1 m, tube radius 0.02 m (bounds +-0.12 x +-0.12 x +-0.02).
vtkSmartPointer<vtkPolyData> Torus() {
  vtkNew<vtkParametricTorus> torus;
  torus->SetRingRadius(0.1);
  torus->SetCrossSectionRadius(0.02);
  vtkNew<vtkParametricFunctionSource> source;
  source->SetParametricFunction(torus);
  source->SetUResolution(128);
  source->SetVResolution(64);
  source->Update();
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->DeepCopy(source->GetOutput());
  return mesh;
}

// An L in the x-y plane, arms 0.2 m long and 0.05 m thick, 0.05 m deep in z, closed.
vtkSmartPointer<vtkPolyData> LShape() {
  vtkNew<vtkPoints> points;
  const double corners[6][2] = {{0, 0}, {0.2, 0}, {0.2, 0.05}, {0.05, 0.05}, {0.05, 0.2}, {0, 0.2}};
  for (const auto& c : corners) points->InsertNextPoint(c[0], c[1], 0);
  vtkNew<vtkCellArray> polys;
  const vtkIdType ids[6] = {0, 1, 2, 3, 4, 5};
  polys->InsertNextCell(6, ids);
  vtkNew<vtkPolyData> outline;
  outline->SetPoints(points);
  outline->SetPolys(polys);
  vtkNew<vtkLinearExtrusionFilter> extrude;
  extrude->SetInputData(outline);
  extrude->SetExtrusionTypeToVectorExtrusion();
  extrude->SetVector(0, 0, 0.05);
  extrude->CappingOn();
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(extrude->GetOutputPort());
  triangles->Update();
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->DeepCopy(triangles->GetOutput());
  return mesh;
}

vtkSmartPointer<vtkPolyData> Sphere(double radius, double startPhi = 0, double endPhi = 180) {
  vtkNew<vtkSphereSource> s;
  s->SetRadius(radius);
  s->SetThetaResolution(96);
  s->SetPhiResolution(96);
  s->SetStartPhi(startPhi);
  s->SetEndPhi(endPhi);
  s->Update();
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->DeepCopy(s->GetOutput());
  return mesh;
}

TEST(Grab, TheHoleOfATorusGrabsNothingItsTubeDoes) {
  GrabRig rig;
  vtkActor* torus = rig.Add(Torus());
  rig.Start();
  vgPickLocators* locators = rig.manipulator->GetPickLocators();
  vgPickLocators::Proximity near;
  // The centre of the hole: inside the bounds, 0.08 m from the tube.
  EXPECT_EQ(rig.At(0, 0, 0), nullptr);
  EXPECT_FALSE(locators->Near(torus, std::array<double, 3>{0, 0, 0}.data(), 0.03, near));
  EXPECT_EQ(rig.At(0.03, 0.03, 0), nullptr);    // 0.038 m from the tube
  EXPECT_EQ(rig.At(0.115, 0.115, 0), nullptr);  // a corner of the bounds: 0.043 m off the tube
  // 0.01 m outside the tube, on x and at 45 degrees: grabbed, at that distance.
  EXPECT_EQ(rig.At(0.13, 0, 0), torus);
  ASSERT_TRUE(locators->Near(torus, std::array<double, 3>{0.13, 0, 0}.data(), 0.03, near));
  EXPECT_FALSE(near.Inside);
  EXPECT_NEAR(near.Distance, 0.01, 2e-4);
  const double d = 0.13 / std::sqrt(2.0);
  EXPECT_EQ(rig.At(d, d, 0), torus);
  // 0.01 m inside the hole's edge, and above the tube: grabbed.
  EXPECT_EQ(rig.At(0.07, 0, 0), torus);
  EXPECT_EQ(rig.At(0.1, 0, 0.045), torus);
  EXPECT_EQ(rig.At(0.1, 0, 0.055), nullptr);  // 0.035 m above it
  // Inside the tube (its centre line): inside a closed surface, 0.02 m deep.
  ASSERT_TRUE(locators->Near(torus, std::array<double, 3>{0, 0.1, 0}.data(), 0.03, near));
  EXPECT_TRUE(near.Inside);
  EXPECT_NEAR(near.Distance, 0.02, 2e-4);
  // With a radius of 0.001 m: inside, its surface farther than the radius.
  ASSERT_TRUE(locators->Near(torus, std::array<double, 3>{0, 0.1, 0}.data(), 0.001, near));
  EXPECT_TRUE(near.Inside);
  EXPECT_EQ(near.Distance, std::numeric_limits<double>::infinity());
  EXPECT_EQ(rig.PressAt(0, 0.1, 0), torus);
  EXPECT_EQ(rig.PressAt(0, 0, 0), nullptr);
}

TEST(Grab, TheEmptyCornerOfAnLGrabsNothingItsArmsDo) {
  GrabRig rig;
  vtkActor* l = rig.Add(LShape());
  rig.Start();
  // The empty corner of the bounds (0.2 x 0.2 x 0.05): 0.1 m or more from the arms.
  EXPECT_EQ(rig.At(0.15, 0.15, 0.025), nullptr);
  EXPECT_EQ(rig.At(0.09, 0.09, 0.025), nullptr);  // 0.04 m from both inner faces
  EXPECT_EQ(rig.At(0.07, 0.07, 0.025), l);        // 0.02 m from both
  // 0.02 m above the lower arm's top face, 0.02 m right of the upper arm: grabbed.
  EXPECT_EQ(rig.At(0.15, 0.07, 0.025), l);
  EXPECT_EQ(rig.At(0.07, 0.15, 0.025), l);
  EXPECT_EQ(rig.At(0.15, 0.09, 0.025), nullptr);  // 0.04 m above it
  // Inside an arm, 0.025 m from its nearest faces; inside the other arm's end.
  vgPickLocators::Proximity near;
  ASSERT_TRUE(rig.manipulator->GetPickLocators()->Near(
      l, std::array<double, 3>{0.15, 0.025, 0.025}.data(), 0.03, near));
  EXPECT_TRUE(near.Inside);
  EXPECT_NEAR(near.Distance, 0.025, 1e-9);
  EXPECT_EQ(rig.PressAt(0.025, 0.19, 0.025), l);
  EXPECT_EQ(rig.PressAt(0.15, 0.15, 0.025), nullptr);
}

TEST(Grab, TheNearestSurfaceWinsAndInsideBeatsNear) {
  GrabRig rig;
  vtkActor* a = rig.Add(Sphere(0.05));
  vtkActor* b = rig.Add(Sphere(0.05));
  b->SetPosition(0.13, 0, 0);  // the gap between them: x in [0.05, 0.08]
  rig.Start();
  EXPECT_EQ(rig.At(0.06, 0, 0), a);            // 0.01 m from a, 0.02 m from b
  EXPECT_EQ(rig.At(0.07, 0, 0), b);            // 0.02 m from a, 0.01 m from b
  EXPECT_EQ(rig.At(0.065, 0, 0.05), nullptr);  // 0.032 m from both
  // A small sphere inside a large one: the tip inside both grabs the inner one.
  vtkActor* outer = rig.Add(Sphere(0.2));
  outer->SetPosition(0, 0.6, 0);
  vtkActor* inner = rig.Add(Sphere(0.03));
  inner->SetPosition(0, 0.6, 0);
  rig.view->Sync();
  EXPECT_EQ(rig.At(0, 0.6, 0.01), inner);
  EXPECT_EQ(rig.At(0, 0.6, 0.1), outer);  // 0.07 m outside the inner one, inside the outer
  // Inside both, both surfaces farther than the radius: the smaller one.
  vtkActor* middle = rig.Add(Sphere(0.1));
  middle->SetPosition(0, 0.6, 0);
  rig.view->Sync();
  EXPECT_EQ(rig.At(0, 0.6, 0.05), middle);  // 0.05 m inside it, 0.15 m inside the outer
  EXPECT_EQ(rig.At(0, 0.6, 0.01), inner);
}

TEST(Grab, TheActorsMatrixScalesTheRadiusAndAnOpenBowlHasNoInside) {
  GrabRig rig;
  vtkActor* scaled = rig.Add(Sphere(0.1));  // 0.2 m in the world
  scaled->SetScale(2.0);
  scaled->SetPosition(1, 0, 0);
  vtkActor* bowl = rig.Add(Sphere(0.1, 90, 180));  // the lower half, open at the top
  bowl->SetPosition(-1, 0, 0);
  rig.Start();
  EXPECT_EQ(rig.At(1.22, 0, 0), scaled);    // 0.02 m off its world surface
  EXPECT_EQ(rig.At(1.25, 0, 0), nullptr);   // 0.05 m (0.025 m in model units)
  EXPECT_EQ(rig.At(1.0, 0.05, 0), scaled);  // inside
  vgPickLocators::Proximity near;
  ASSERT_TRUE(rig.manipulator->GetPickLocators()->Near(
      scaled, std::array<double, 3>{1.22, 0, 0}.data(), 0.03, near));
  EXPECT_NEAR(near.Distance, 0.02, 5e-4);
  // The centre of the bowl's sphere: in its bounds, 0.1 m from its cells, and not inside.
  EXPECT_EQ(rig.At(-1.0, 0, 0), nullptr);
  EXPECT_EQ(rig.At(-1.0, -0.08, 0), bowl);  // 0.02 m above its bottom
}

TEST(Grab, AChangedMeshIsGrabbedWhereItIsNow) {
  GrabRig rig;
  auto mesh = Sphere(0.05);
  vtkActor* ball = rig.Add(mesh);
  rig.Start();
  EXPECT_EQ(rig.At(0, 0, 0), ball);
  const int builds = rig.manipulator->GetPickLocators()->GetBuildCount();
  EXPECT_EQ(rig.At(0.06, 0, 0), ball);  // no rebuild while the mesh stays
  EXPECT_EQ(rig.manipulator->GetPickLocators()->GetBuildCount(), builds);
  vtkPoints* points = mesh->GetPoints();
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i) {
    double p[3];
    points->GetPoint(i, p);
    points->SetPoint(i, p[0] + 0.3, p[1], p[2]);
  }
  points->Modified();
  mesh->Modified();
  EXPECT_EQ(rig.At(0, 0, 0), nullptr);
  EXPECT_EQ(rig.At(0.3, 0, 0), ball);
  EXPECT_EQ(rig.manipulator->GetPickLocators()->GetBuildCount(), builds + 1);
}

}  // namespace
