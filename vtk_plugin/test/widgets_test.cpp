// VTK's own 3-D widgets under the 6-DOF mouse: a scripted hand path is pushed through the
// plugin's in-process input source, the attached tracker style turns it into Move3DEvent and
// Select3DEvent on the interactor, and the widgets (which bind those events in VTK 9.1) move
// and resize. The assertions are the widgets' representation numbers.
#include <array>

#include <gtest/gtest.h>
#include <vtkBoxRepresentation.h>
#include <vtkBoxWidget2.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkHandleWidget.h>
#include <vtkImplicitPlaneRepresentation.h>
#include <vtkImplicitPlaneWidget2.h>
#include <vtkPointHandleRepresentation3D.h>

#include "app_under_test.hpp"
#include "vg/vtk/vgManipulator.h"

namespace {

using vg::test::Feeder;
using vg::test::Vec3;

// An application with a trackball style and no actors, the tracker attached.
struct WidgetRig {
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderWindowInteractor> interactor;
  vtkNew<vtkInteractorStyleTrackballCamera> trackball;
  vtkSmartPointer<vgInteractorStyleTracker> tracker;
  int interactions{0};
  vtkNew<vtkCallbackCommand> counter;

  WidgetRig() {
    window->SetOffScreenRendering(1);
    window->SetSize(400, 300);
    window->AddRenderer(renderer);
    interactor->SetRenderWindow(window);
    interactor->SetInteractorStyle(trackball);
    renderer->GetActiveCamera()->SetPosition(0, 0, 1.5);
    renderer->GetActiveCamera()->SetFocalPoint(0, 0, 0);
    counter->SetClientData(&interactions);
    counter->SetCallback(
        [](vtkObject*, unsigned long, void* client, void*) { ++*static_cast<int*>(client); });
  }
  void Attach() {
    window->Render();
    tracker = vtkSmartPointer<vgInteractorStyleTracker>::New();
    ASSERT_TRUE(tracker->AttachTo(interactor, renderer));
  }
  ~WidgetRig() {
    if (tracker) tracker->Detach();
  }
  // The hand from `from` to `to` in `steps` poses with the trigger held, then released.
  void Drag(Feeder& feed, const Vec3& from, const Vec3& to, int steps) {
    feed.Hand(from);
    feed.Trigger(true);
    for (int k = 1; k <= steps; ++k) {
      const double f = static_cast<double>(k) / steps;
      feed.Hand({from[0] + f * (to[0] - from[0]), from[1] + f * (to[1] - from[1]),
                 from[2] + f * (to[2] - from[2])});
    }
    feed.Trigger(false);
  }
};

std::array<double, 6> Bounds(vtkBoxRepresentation* rep) {
  const double* b = rep->GetBounds();
  return {b[0], b[1], b[2], b[3], b[4], b[5]};
}

TEST(Widgets, TheBoxWidgetMovesAndResizesWithThe6DofMouse) {
  WidgetRig rig;
  vtkNew<vtkBoxWidget2> box;
  vtkNew<vtkBoxRepresentation> rep;
  box->SetInteractor(rig.interactor);
  box->SetRepresentation(rep);
  rep->SetPlaceFactor(1.0);
  double placed[6] = {-0.1, 0.1, -0.05, 0.05, -0.1, 0.1};
  rep->PlaceWidget(placed);
  box->On();
  box->AddObserver(vtkCommand::InteractionEvent, rig.counter);
  rig.Attach();
  Feeder feed(rig.tracker);

  // Inside the box: the whole box follows the hand, 10 cm right and 5 cm towards the user.
  rig.Drag(feed, {0.0, 0.0, 0.0}, {0.1, 0.0, 0.05}, 10);
  auto b = Bounds(rep);
  EXPECT_NEAR(b[0], 0.0, 1e-9);
  EXPECT_NEAR(b[1], 0.2, 1e-9);
  EXPECT_NEAR(b[2], -0.05, 1e-9);
  EXPECT_NEAR(b[3], 0.05, 1e-9);
  EXPECT_NEAR(b[4], -0.05, 1e-9);
  EXPECT_NEAR(b[5], 0.15, 1e-9);
  EXPECT_EQ(rig.interactions, 10);
  EXPECT_EQ(rig.tracker->GetManipulator()->GetGrabbed(), nullptr);

  // The +x face's handle (its centre): only that face moves, 4 cm further out.
  rig.Drag(feed, {0.2, 0.0, 0.05}, {0.24, 0.0, 0.05}, 4);
  b = Bounds(rep);
  EXPECT_NEAR(b[0], 0.0, 1e-9);
  EXPECT_NEAR(b[1], 0.24, 1e-9);
  EXPECT_NEAR(b[2], -0.05, 1e-9);
  EXPECT_NEAR(b[3], 0.05, 1e-9);
  EXPECT_NEAR(b[4], -0.05, 1e-9);
  EXPECT_NEAR(b[5], 0.15, 1e-9);

  // Far from the box the trigger does nothing to it.
  rig.Drag(feed, {-0.4, 0.3, 0.0}, {-0.3, 0.3, 0.0}, 4);
  const auto after = Bounds(rep);
  for (int k = 0; k < 6; ++k) EXPECT_DOUBLE_EQ(after[k], b[k]);
}

TEST(Widgets, TheHandleWidgetFollowsThe6DofMouse) {
  WidgetRig rig;
  vtkNew<vtkHandleWidget> handle;
  vtkNew<vtkPointHandleRepresentation3D> rep;
  handle->SetInteractor(rig.interactor);
  handle->SetRepresentation(rep);
  double start[3] = {0.2, 0.0, 0.0};
  rep->SetWorldPosition(start);
  handle->On();
  handle->AddObserver(vtkCommand::InteractionEvent, rig.counter);
  rig.Attach();
  Feeder feed(rig.tracker);
  rig.Drag(feed, {0.2, 0.0, 0.0}, {0.25, 0.03, -0.02}, 5);
  const double* p = rep->GetWorldPosition();
  EXPECT_NEAR(p[0], 0.25, 1e-9);
  EXPECT_NEAR(p[1], 0.03, 1e-9);
  EXPECT_NEAR(p[2], -0.02, 1e-9);
  EXPECT_EQ(rig.interactions, 5);
  // Released: the hand moves on, the handle stays.
  feed.Hand({0.1, 0.1, 0.1});
  p = rep->GetWorldPosition();
  EXPECT_NEAR(p[0], 0.25, 1e-9);
}

TEST(Widgets, TheImplicitPlaneWidgetIsPushedAlongItsNormal) {
  WidgetRig rig;
  vtkNew<vtkImplicitPlaneWidget2> plane;
  vtkNew<vtkImplicitPlaneRepresentation> rep;
  plane->SetInteractor(rig.interactor);
  plane->SetRepresentation(rep);
  rep->SetPlaceFactor(1.0);
  double placed[6] = {-0.3, -0.1, -0.1, 0.1, -0.1, 0.1};
  rep->PlaceWidget(placed);
  rep->SetOrigin(-0.2, 0.0, 0.0);
  rep->SetNormal(1.0, 0.0, 0.0);
  plane->On();
  plane->AddObserver(vtkCommand::InteractionEvent, rig.counter);
  rig.Attach();
  Feeder feed(rig.tracker);
  // On the plane, away from its normal arrow and origin sphere: 3 cm along the normal.
  rig.Drag(feed, {-0.2, 0.05, 0.02}, {-0.17, 0.05, 0.02}, 3);
  const double* o = rep->GetOrigin();
  const double* n = rep->GetNormal();
  EXPECT_NEAR(o[0], -0.17, 1e-9);
  EXPECT_NEAR(o[1], 0.0, 1e-9);
  EXPECT_NEAR(o[2], 0.0, 1e-9);
  EXPECT_NEAR(n[0], 1.0, 1e-9);
  EXPECT_NEAR(n[1], 0.0, 1e-9);
  EXPECT_NEAR(n[2], 0.0, 1e-9);
  EXPECT_EQ(rig.interactions, 3);
}

}  // namespace
