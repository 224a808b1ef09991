// The new user's run (docs/vtk.md, "Use it from any VTK application"): a plain VTK application
// with a trackball style, a box widget, two actors sharing one vtkProperty and one with a
// Position of its own, the tracker attached beside it and fed through the in-process input
// source. What the application set up must keep working and stay as it was.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <vtkActor.h>
#include <vtkBoxRepresentation.h>
#include <vtkBoxWidget2.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkCubeSource.h>
#include <vtkEventData.h>
#include <vtkImageData.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPropCollection.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderWindowInteractor3D.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include "app_under_test.hpp"
#include "vg/vtk/vgAttach.h"
#include "vg/vtk/vgHeadTracker.h"
#include "vg/vtk/vgInteractorStyleTracker.h"
#include "vg/vtk/vgLaserSelector.h"
#include "vg/vtk/vgManipulator.h"
#include "vg/vtk/vgSceneView.h"
#include "vg/vtk/vgStatusOverlay.h"
#include "vg/vtk/vgTrackerInputSource.h"
#include "vg/vtk/vgTrackerMath.h"

namespace {

using vg::test::App;
using vg::test::Feeder;
using vg::test::Observers;
using vg::test::Printed;
using vg::test::Translation;

// The trackball drag the application's user makes: 60 px to the right from the centre.
void DragWithTheMouse(App& app) {
  vtkRenderWindowInteractor* i = app.interactor;
  i->SetEventInformation(200, 150, 0, 0);
  i->InvokeEvent(vtkCommand::LeftButtonPressEvent);
  for (int x = 210; x <= 260; x += 10) {
    i->SetEventInformation(x, 150, 0, 0);
    i->InvokeEvent(vtkCommand::MouseMoveEvent);
  }
  i->InvokeEvent(vtkCommand::LeftButtonReleaseEvent);
}

std::array<double, 3> CameraPosition(App& app) {
  std::array<double, 3> p{};
  app.renderer->GetActiveCamera()->GetPosition(p.data());
  return p;
}

std::vector<unsigned char> Pixels(App& app) {
  app.window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(app.window);
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkUnsignedCharArray* a =
      vtkUnsignedCharArray::SafeDownCast(grab->GetOutput()->GetPointData()->GetScalars());
  return std::vector<unsigned char>(a->GetPointer(0), a->GetPointer(0) + a->GetNumberOfValues());
}

TEST(Attach, TheApplicationsTrackballStillRotatesTheCamera) {
  App plain;
  const auto before = CameraPosition(plain);
  DragWithTheMouse(plain);
  const auto expected = CameraPosition(plain);
  ASSERT_GT(vg::test::Distance(before, expected), 0.05);  // the drag does rotate

  App app;
  vgInteractorStyleTracker* tracker = app.Attach();
  ASSERT_NE(tracker, nullptr);
  EXPECT_EQ(app.interactor->GetInteractorStyle(), app.trackball.Get());
  DragWithTheMouse(app);
  EXPECT_LT(vg::test::Distance(CameraPosition(app), expected), 1e-9);
}

TEST(Attach, TheTrackersTimerTicksDoNotMoveTheApplicationsCamera) {
  App app;
  vgInteractorStyleTracker* tracker = app.Attach();
  ASSERT_GE(tracker->GetInputTimerId(), 0);
  vtkRenderWindowInteractor* i = app.interactor;
  int id = tracker->GetInputTimerId();
  // Without a drag the tick is the tracker's only: it drains the input.
  Feeder feed(tracker);
  tracker->GetInputSource()->Push(feed.PoseAt({0.3, 0.0, 0.0}));
  i->InvokeEvent(vtkCommand::TimerEvent, &id);
  EXPECT_EQ(tracker->GetMove3DEventCount(), 1u);
  // A tick that applied something renders the window; one with nothing new does not.
  int renders = 0;
  vtkNew<vtkCallbackCommand> countRenders;
  countRenders->SetClientData(&renders);
  countRenders->SetCallback(
      [](vtkObject*, unsigned long, void* client, void*) { ++*static_cast<int*>(client); });
  app.window->AddObserver(vtkCommand::EndEvent, countRenders);
  tracker->GetInputSource()->Push(feed.PoseAt({0.3, 0.01, 0.0}));
  i->InvokeEvent(vtkCommand::TimerEvent, &id);
  EXPECT_EQ(renders, 1);
  i->InvokeEvent(vtkCommand::TimerEvent, &id);
  EXPECT_EQ(renders, 1);
  app.window->RemoveObserver(countRenders);
  // Another interval: the attached style's timer is replaced, its ticks still its own.
  tracker->StartInputTimer(20);
  ASSERT_NE(tracker->GetInputTimerId(), id);
  EXPECT_EQ(i->GetTimerDuration(tracker->GetInputTimerId()), 20u);
  id = tracker->GetInputTimerId();
  // In a trackball drag (the style holds the interactor's focus): a trackball rotates again
  // on every timer tick it sees; the tracker's ticks are drained and leave the camera alone.
  i->SetEventInformation(200, 150, 0, 0);
  i->InvokeEvent(vtkCommand::LeftButtonPressEvent);
  i->SetEventInformation(230, 150, 0, 0);
  i->InvokeEvent(vtkCommand::MouseMoveEvent);
  const auto during = CameraPosition(app);
  for (int k = 0; k < 5; ++k) {
    tracker->GetInputSource()->Push(feed.PoseAt({0.3, 0.01 * k, 0.0}));
    i->InvokeEvent(vtkCommand::TimerEvent, &id);
  }
  EXPECT_LT(vg::test::Distance(CameraPosition(app), during), 1e-12);
  EXPECT_EQ(tracker->GetAppliedCount(), 7u);
  // The next mouse step rotates as much as the first (30 px): nothing was lost or added.
  i->SetEventInformation(260, 150, 0, 0);
  i->InvokeEvent(vtkCommand::MouseMoveEvent);
  App control;
  control.interactor->SetEventInformation(200, 150, 0, 0);
  control.interactor->InvokeEvent(vtkCommand::LeftButtonPressEvent);
  for (int x : {230, 260}) {
    control.interactor->SetEventInformation(x, 150, 0, 0);
    control.interactor->InvokeEvent(vtkCommand::MouseMoveEvent);
  }
  EXPECT_LT(vg::test::Distance(CameraPosition(app), CameraPosition(control)), 1e-9);
  // Somebody else's timer reaches the trackball as before (and rotates it again).
  const auto before = CameraPosition(app);
  int other = id + 1000;
  i->InvokeEvent(vtkCommand::TimerEvent, &other);
  EXPECT_GT(vg::test::Distance(CameraPosition(app), before), 1e-6);
  i->InvokeEvent(vtkCommand::LeftButtonReleaseEvent);
  control.interactor->InvokeEvent(vtkCommand::LeftButtonReleaseEvent);
}

TEST(Attach, NothingIsDrawnUntilARoleNeedsIt) {
  App app;
  app.box->Off();  // the image comparison is about the tracker's props
  const auto plain = Pixels(app);
  vgInteractorStyleTracker* tracker = app.Attach();
  tracker->ProcessInput();
  EXPECT_EQ(Pixels(app), plain);  // no white quad, no overlay, no cursor
  EXPECT_FALSE(tracker->GetLaserSelector()->IsCalibrationImageShown());

  Feeder feed(tracker);
  feed.Status("laser");  // the laser tracker is calibrating: now the white image is wanted
  EXPECT_TRUE(tracker->GetLaserSelector()->IsCalibrationImageShown());
  EXPECT_TRUE(tracker->GetStatusOverlay()->GetActor()->GetVisibility());
  feed.Screen("laser");
  EXPECT_FALSE(tracker->GetLaserSelector()->IsCalibrationImageShown());
  EXPECT_NE(Pixels(app), plain);  // the overlay shows the laser's state
  // An application with its own status display turns the overlay off for good.
  tracker->SetStatusOverlayVisible(false);
  feed.Status("laser");
  EXPECT_FALSE(tracker->GetStatusOverlay()->GetActor()->GetVisibility());
  EXPECT_EQ(Pixels(app), plain);
}

TEST(Attach, TheBoxWidgetTakesThe6DofMouseBeforeTheGrab) {
  App app;
  vgInteractorStyleTracker* tracker = app.Attach();
  Feeder feed(tracker);
  // The widget's box encloses the shared-property actor `left` (centre (-0.2, 0, 0)).
  const auto leftBefore = Translation(app.left->GetMatrix());
  double b0[6];
  app.BoxBounds(b0);
  feed.Hand({-0.2, 0.0, 0.0});
  feed.Trigger(true);
  EXPECT_EQ(tracker->GetManipulator()->GetGrabbed(), nullptr);  // the widget has it
  feed.Hand({-0.15, 0.02, 0.0});
  feed.Trigger(false);
  double b1[6];
  app.BoxBounds(b1);
  EXPECT_NEAR(b1[0] - b0[0], 0.05, 1e-9);
  EXPECT_NEAR(b1[1] - b0[1], 0.05, 1e-9);
  EXPECT_NEAR(b1[2] - b0[2], 0.02, 1e-9);
  EXPECT_LT(vg::test::Distance(Translation(app.left->GetMatrix()), leftBefore), 1e-12);

  // Outside the widget the style grabs: the right actor follows the hand.
  const auto rightBefore = Translation(app.right->GetMatrix());
  feed.Hand({0.2, 0.0, 0.0});
  feed.Trigger(true);
  EXPECT_EQ(tracker->GetManipulator()->GetGrabbed(), app.right.Get());
  feed.Hand({0.2, 0.05, 0.0});
  feed.Trigger(false);
  const auto rightAfter = Translation(app.right->GetMatrix());
  EXPECT_NEAR(rightAfter[1] - rightBefore[1], 0.05, 1e-9);
  double b2[6];
  app.BoxBounds(b2);
  for (int k = 0; k < 6; ++k) EXPECT_DOUBLE_EQ(b2[k], b1[k]);  // the widget did not move
}

TEST(Attach, SharedPropertyAndPositionsStayTheApplications) {
  App app;
  vgInteractorStyleTracker* tracker = app.Attach();
  Feeder feed(tracker);
  vtkProperty* shared = app.shared;
  const std::string sharedBefore = Printed(shared);
  vtkMatrix4x4* ownMatrix = app.placed->GetUserMatrix();
  vtkNew<vtkMatrix4x4> ownBefore;
  ownBefore->DeepCopy(ownMatrix);
  const auto worldBefore = Translation(app.placed->GetMatrix());

  // Grab the right actor (shares the property with the left one, inside the widget's box).
  feed.Hand({0.2, 0.0, 0.0});
  feed.Trigger(true);
  ASSERT_EQ(tracker->GetManipulator()->GetGrabbed(), app.right.Get());
  EXPECT_NE(app.right->GetProperty(), shared);  // a copy while tinted
  EXPECT_EQ(app.left->GetProperty(), shared);
  feed.Trigger(false);
  EXPECT_EQ(app.right->GetProperty(), shared);
  EXPECT_EQ(Printed(shared), sharedBefore);  // colour, ambient 0.3: untouched

  // The placed actor (Position (0, 0.25, 0) and its own UserMatrix) moves 0.1 m in x.
  feed.Hand({worldBefore[0], worldBefore[1], worldBefore[2]});
  feed.Trigger(true);
  ASSERT_EQ(tracker->GetManipulator()->GetGrabbed(), app.placed.Get());
  feed.Hand({worldBefore[0] + 0.1, worldBefore[1], worldBefore[2]});
  feed.Trigger(false);
  const auto worldAfter = Translation(app.placed->GetMatrix());
  EXPECT_NEAR(worldAfter[0] - worldBefore[0], 0.1, 1e-9);
  double position[3];
  app.placed->GetPosition(position);
  EXPECT_DOUBLE_EQ(position[0], 0.0);
  EXPECT_DOUBLE_EQ(position[1], 0.25);
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c)
      EXPECT_DOUBLE_EQ(ownMatrix->GetElement(r, c), ownBefore->GetElement(r, c));
  }
  // The application's own matrix is still in effect: changing it still moves the actor.
  ownMatrix->SetElement(2, 3, ownMatrix->GetElement(2, 3) + 0.05);
  ownMatrix->Modified();
  EXPECT_NEAR(Translation(app.placed->GetMatrix())[2] - worldAfter[2], 0.05, 1e-9);

  app.Detach();
  EXPECT_EQ(app.right->GetProperty(), shared);
  EXPECT_EQ(Printed(shared), sharedBefore);
  app.placed->GetPosition(position);
  EXPECT_DOUBLE_EQ(position[1], 0.25);
  EXPECT_NEAR(Translation(app.placed->GetMatrix())[0] - worldBefore[0], 0.1, 1e-9);  // stays
}

TEST(Attach, ActorsAddedOrRemovedLaterAreFollowed) {
  App app;
  vgInteractorStyleTracker* tracker = app.Attach();
  Feeder feed(tracker);
  vtkNew<vtkActor> late;
  late->SetMapper(app.cubeMapper);
  late->SetPosition(0.0, -0.25, 0.0);
  app.renderer->AddActor(late);
  feed.Hand({0.0, -0.25, 0.0});
  feed.Trigger(true);
  EXPECT_EQ(tracker->GetManipulator()->GetGrabbed(), late.Get());
  feed.Hand({0.0, -0.2, 0.0});
  feed.Trigger(false);
  EXPECT_NEAR(Translation(late->GetMatrix())[1], -0.2, 1e-9);
  EXPECT_DOUBLE_EQ(late->GetPosition()[1], -0.25);

  // Removed: not grabbable any more, and a held actor that goes is let go.
  app.renderer->RemoveActor(late);
  feed.Hand({0.0, -0.2, 0.0});
  feed.Trigger(true);
  EXPECT_EQ(tracker->GetManipulator()->GetGrabbed(), nullptr);
  feed.Trigger(false);
  feed.Hand({0.2, 0.0, 0.0});
  feed.Trigger(true);
  ASSERT_EQ(tracker->GetManipulator()->GetGrabbed(), app.right.Get());
  app.renderer->RemoveActor(app.right);
  feed.Hand({0.2, 0.02, 0.0});
  EXPECT_EQ(tracker->GetManipulator()->GetGrabbed(), nullptr);
  EXPECT_EQ(app.right->GetProperty(), app.shared.Get());  // its tint went with it
}

TEST(Attach, AFailedAttachChangesNothing) {
  App app;
  const std::string observers = Observers(app.interactor);
  const std::string renderer = Printed(app.renderer);
  const std::string left = Printed(app.left);
  const std::string placed = Printed(app.placed);
  const int props = app.renderer->GetViewProps()->GetNumberOfItems();
  // An unusable DDS configuration.
  const char* old = std::getenv("CYCLONEDDS_URI");
  const std::string saved = old ? old : "";
  setenv("CYCLONEDDS_URI", "file:///nonexistent/vg-no-such-config.xml", 1);
  EXPECT_EQ(vgAttachTrackerStyle(app.interactor, app.renderer, nullptr, 7), nullptr);
  if (old) {
    setenv("CYCLONEDDS_URI", saved.c_str(), 1);
  } else {
    unsetenv("CYCLONEDDS_URI");
  }
  // A domain DDS refuses, an interaction file that does not exist, a renderer of another
  // window.
  EXPECT_EQ(vgAttachTrackerStyle(app.interactor, app.renderer, nullptr, 300), nullptr);
  EXPECT_EQ(vgAttachTrackerStyle(app.interactor, app.renderer, "/nonexistent/i.json", 7), nullptr);
  vtkNew<vtkRenderer> elsewhere;
  vtkNew<vgInteractorStyleTracker> style;
  EXPECT_FALSE(style->AttachTo(app.interactor, elsewhere));

  EXPECT_EQ(app.interactor->GetInteractorStyle(), app.trackball.Get());
  EXPECT_EQ(app.renderer->GetViewProps()->GetNumberOfItems(), props);
  EXPECT_EQ(Observers(app.interactor), observers);
  EXPECT_EQ(Printed(app.renderer), renderer);
  EXPECT_EQ(Printed(app.left), left);
  EXPECT_EQ(Printed(app.placed), placed);
}

TEST(Attach, DetachRestoresTheApplication) {
  App app;
  app.box->Off();  // the image comparison is about the tracker's props
  const std::string observers = Observers(app.interactor);
  const int props = app.renderer->GetViewProps()->GetNumberOfItems();
  const auto plain = Pixels(app);
  vgInteractorStyleTracker* tracker = app.Attach();
  Feeder feed(tracker);
  feed.Status("laser");
  feed.Hand({0.2, 0.0, 0.0});  // hovering nothing, the cursor shows
  feed.Trigger(true);          // holding the right actor: tinted
  EXPECT_NE(Observers(app.interactor), observers);
  EXPECT_GT(app.renderer->GetViewProps()->GetNumberOfItems(), props);
  app.Detach();
  EXPECT_EQ(Observers(app.interactor), observers);
  EXPECT_EQ(app.renderer->GetViewProps()->GetNumberOfItems(), props);
  EXPECT_EQ(app.right->GetProperty(), app.shared.Get());
  EXPECT_EQ(app.interactor->GetInteractorStyle(), app.trackball.Get());
  EXPECT_EQ(Pixels(app), plain);  // the right actor was not moved: the same image
  DragWithTheMouse(app);          // and the trackball works as before
  App control;
  DragWithTheMouse(control);
  EXPECT_LT(vg::test::Distance(CameraPosition(app), CameraPosition(control)), 1e-9);
}

TEST(Attach, ObserversSeeTheInteractionAndPickEvents) {
  App app;
  vgInteractorStyleTracker* tracker = app.Attach();
  Feeder feed(tracker);
  std::map<unsigned long, int> seen;
  vtkNew<vtkCallbackCommand> count;
  count->SetClientData(&seen);
  count->SetCallback([](vtkObject*, unsigned long event, void* client, void*) {
    ++(*static_cast<std::map<unsigned long, int>*>(client))[event];
  });
  for (unsigned long e : {vtkCommand::StartInteractionEvent, vtkCommand::InteractionEvent,
                          vtkCommand::EndInteractionEvent, vtkCommand::PickEvent})
    tracker->AddObserver(e, count);
  vtkProp* picked = nullptr;
  vtkNew<vtkCallbackCommand> pick;
  pick->SetClientData(&picked);
  pick->SetCallback([](vtkObject*, unsigned long, void* client, void* call) {
    *static_cast<vtkProp**>(client) = static_cast<vtkProp*>(call);
  });
  tracker->AddObserver(vtkCommand::PickEvent, pick);
  feed.Hand({0.2, 0.0, 0.0});
  feed.Trigger(true);
  feed.Hand({0.2, 0.01, 0.0});
  feed.Hand({0.2, 0.02, 0.0});
  feed.Trigger(false);
  EXPECT_EQ(seen[vtkCommand::PickEvent], 1);
  EXPECT_EQ(picked, app.right.Get());
  EXPECT_EQ(seen[vtkCommand::StartInteractionEvent], 1);
  EXPECT_EQ(seen[vtkCommand::InteractionEvent], 2);
  EXPECT_EQ(seen[vtkCommand::EndInteractionEvent], 1);
}

TEST(Attach, EventsCarryTheConfiguredDeviceAndThePhysicalToWorldPose) {
  App app;
  vgInteractorStyleTracker* tracker = app.Attach();
  tracker->SetEventDevice(vtkEventDataDevice::GenericTracker);
  vtkNew<vtkMatrix4x4> p2w;  // tracker frame = world, shifted 1 m in x
  p2w->SetElement(0, 3, 1.0);
  tracker->SetPhysicalToWorldMatrix(p2w);
  struct Seen {
    int device{-2};
    double position[3]{0, 0, 0};
    int selects{0};
  } seen;
  vtkNew<vtkCallbackCommand> watch;
  watch->SetClientData(&seen);
  watch->SetCallback([](vtkObject*, unsigned long event, void* client, void* call) {
    auto* s = static_cast<Seen*>(client);
    auto* ed = static_cast<vtkEventData*>(call)->GetAsEventDataDevice3D();
    s->device = static_cast<int>(ed->GetDevice());
    ed->GetWorldPosition(s->position);
    if (event == vtkCommand::Select3DEvent) ++s->selects;
  });
  app.interactor->AddObserver(vtkCommand::Move3DEvent, watch, 0.9f);
  app.interactor->AddObserver(vtkCommand::Select3DEvent, watch, 0.9f);
  Feeder feed(tracker);
  feed.Physical({0.1, 0.2, 0.3});
  EXPECT_EQ(seen.device, static_cast<int>(vtkEventDataDevice::GenericTracker));
  EXPECT_NEAR(seen.position[0], 1.1, 1e-12);
  EXPECT_NEAR(seen.position[1], 0.2, 1e-12);
  EXPECT_NEAR(seen.position[2], 0.3, 1e-12);
  feed.Trigger(true);
  EXPECT_EQ(seen.selects, 1);
  EXPECT_EQ(tracker->GetMove3DEventCount(), 1u);
  EXPECT_EQ(tracker->GetSelect3DEventCount(), 1u);
  // Another device's events are not the tracker's: the style leaves them alone.
  vtkNew<vtkEventDataDevice3D> other;
  other->SetDevice(vtkEventDataDevice::RightController);
  other->SetType(vtkCommand::Move3DEvent);
  app.interactor->InvokeEvent(vtkCommand::Move3DEvent, other);
  EXPECT_EQ(tracker->GetMove3DEventCount(), 1u);
}

}  // namespace

namespace {

TEST(Attach, TheEventDeviceComesFromTheInteractionFile) {
  const auto file = std::filesystem::temp_directory_path() / "vg_attach_event_device.json";
  std::ofstream(file) << R"({"interaction": {"event_device": "LeftController"}})";
  App app;
  app.tracker = vtkSmartPointer<vgInteractorStyleTracker>::New();
  ASSERT_TRUE(app.tracker->LoadInteractionFile(file.c_str()));
  std::filesystem::remove(file);
  EXPECT_EQ(app.tracker->GetEventDevice(), vtkEventDataDevice::LeftController);
  ASSERT_TRUE(app.tracker->AttachTo(app.interactor, app.renderer));
  int device = -2;
  vtkNew<vtkCallbackCommand> watch;
  watch->SetClientData(&device);
  watch->SetCallback([](vtkObject*, unsigned long, void* client, void* call) {
    auto* ed = static_cast<vtkEventData*>(call)->GetAsEventDataDevice3D();
    *static_cast<int*>(client) = static_cast<int>(ed->GetDevice());
  });
  app.interactor->AddObserver(vtkCommand::Move3DEvent, watch, 0.9f);
  Feeder feed(app.tracker);
  feed.Hand({0.2, 0.0, 0.0});
  EXPECT_EQ(device, static_cast<int>(vtkEventDataDevice::LeftController));
  feed.Trigger(true);  // the style answers its own device's events: a grab
  EXPECT_EQ(app.tracker->GetManipulator()->GetGrabbed(), app.right.Get());
  feed.Trigger(false);
}

}  // namespace

namespace {

// The screen pixel (1024 x 768 screen on the 400 x 300 window) that shows world point `w`.
std::array<double, 2> ScreenPixelOf(App& app, const vg::test::Vec3& w) {
  app.renderer->SetWorldPoint(w[0], w[1], w[2], 1.0);
  app.renderer->WorldToDisplay();
  double d[3];
  app.renderer->GetDisplayPoint(d);
  return {d[0] / 400 * 1024, (300 - d[1]) / 300 * 768};
}

TEST(Attach, TheLaserSelectsAndDragsTheApplicationsActorsWithoutRewritingThem) {
  App app;
  vgInteractorStyleTracker* tracker = app.Attach();
  Feeder feed(tracker);
  feed.Screen("laser");
  app.window->Render();
  const std::string sharedBefore = Printed(app.shared);
  const auto px = ScreenPixelOf(app, {0.2, 0.0, 0.05});  // the right actor's front face
  feed.Cursor(px[0], px[1]);
  EXPECT_EQ(tracker->GetSceneView()->GetHovered(), app.right.Get());
  EXPECT_NE(app.right->GetProperty(), app.shared.Get());  // tinted: its own copy
  EXPECT_EQ(app.left->GetProperty(), app.shared.Get());
  feed.Trigger(true, "laser");
  EXPECT_EQ(tracker->GetSceneView()->GetSelected(), app.right.Get());
  const auto before = Translation(app.right->GetMatrix());
  feed.Cursor(px[0], px[1] - 64);  // up the screen
  feed.Trigger(false, "laser");
  const auto after = Translation(app.right->GetMatrix());
  EXPECT_GT(after[1] - before[1], 0.05);  // dragged up in the view plane
  EXPECT_NEAR(after[0] - before[0], 0.0, 1e-6);
  EXPECT_DOUBLE_EQ(app.right->GetPosition()[0], 0.2);
  EXPECT_DOUBLE_EQ(app.right->GetPosition()[1], 0.0);
  EXPECT_EQ(Printed(app.shared), sharedBefore);
  app.Detach();
  EXPECT_EQ(app.right->GetProperty(), app.shared.Get());  // the selection's tint is gone
}

TEST(Attach, DetachPutsBackTheCameraHeadTrackingChanged) {
  App app;
  vgInteractorStyleTracker* tracker = app.Attach();
  auto in = tracker->GetInteraction();
  in.roles.head = "head";
  in.stereo = {vg::scene::StereoMode::SplitViewportHorizontal, 0.07};
  tracker->SetInteraction(in);
  vtkCamera* camera = app.renderer->GetActiveCamera();
  camera->SetViewAngle(37.5);
  vtkNew<vtkCamera> before;
  before->DeepCopy(camera);
  const int stereoType = app.window->GetStereoType();
  ASSERT_EQ(app.window->GetStereoRender(), 0);
  Feeder feed(tracker);
  feed.PoseOf("head", {0.05, 0.1, 0.9});
  EXPECT_TRUE(camera->GetUseOffAxisProjection());
  // The interaction's stereo: split viewport, the camera's eyes 0.07 m apart.
  EXPECT_EQ(app.window->GetStereoRender(), 1);
  EXPECT_EQ(app.window->GetStereoType(), VTK_STEREO_SPLITVIEWPORT_HORIZONTAL);
  EXPECT_DOUBLE_EQ(camera->GetEyeSeparation(), vgHeadTracker::kCameraEyeSeparationScale * 0.07);
  app.window->Render();
  app.Detach();
  EXPECT_FALSE(camera->GetUseOffAxisProjection());
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(camera->GetPosition()[k], before->GetPosition()[k]);
    EXPECT_EQ(camera->GetFocalPoint()[k], before->GetFocalPoint()[k]);
    EXPECT_EQ(camera->GetViewUp()[k], before->GetViewUp()[k]);
  }
  EXPECT_EQ(camera->GetViewAngle(), 37.5);
  EXPECT_EQ(camera->GetEyeSeparation(), before->GetEyeSeparation());
  EXPECT_EQ(app.window->GetStereoRender(), 0);
  EXPECT_EQ(app.window->GetStereoType(), stereoType);
}

}  // namespace

namespace {

TEST(Attach, AStyleCanBeAttachedAgainAfterDetach) {
  App app;
  const std::string observers = Observers(app.interactor);
  const int props = app.renderer->GetViewProps()->GetNumberOfItems();
  vgInteractorStyleTracker* tracker = app.Attach();
  app.Detach();
  ASSERT_TRUE(tracker->AttachTo(app.interactor, app.renderer));
  EXPECT_EQ(app.renderer->GetViewProps()->GetNumberOfItems(), props + 5);  // its props again
  Feeder feed(tracker);
  feed.Hand({0.2, 0.0, 0.0});
  EXPECT_TRUE(tracker->GetManipulator()->GetCursorActor()->GetVisibility());
  feed.Trigger(true);
  EXPECT_EQ(tracker->GetManipulator()->GetGrabbed(), app.right.Get());
  feed.Trigger(false);
  app.Detach();
  EXPECT_EQ(Observers(app.interactor), observers);
  EXPECT_EQ(app.renderer->GetViewProps()->GetNumberOfItems(), props);
}

}  // namespace

namespace {

TEST(Attach, AVtkRenderWindowInteractor3DGetsTheDevicesPhysicalAndWorldPoses) {
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(200, 150);
  window->AddRenderer(renderer);
  vtkNew<vtkRenderWindowInteractor3D> interactor;
  interactor->SetRenderWindow(window);
  vtkNew<vgInteractorStyleTracker> tracker;
  ASSERT_TRUE(tracker->AttachTo(interactor, renderer));
  Feeder feed(tracker);
  feed.Physical({0.1, -0.05, 0.7});  // camera frame; world = Rz(180) p + (0, 0, -0.6)
  const int pointer = static_cast<int>(vtkEventDataDevice::RightController);
  vtkNew<vtkMatrix4x4> physical;
  interactor->GetPhysicalEventPose(physical, pointer);
  EXPECT_NEAR(physical->GetElement(0, 3), 0.1, 1e-12);
  EXPECT_NEAR(physical->GetElement(1, 3), -0.05, 1e-12);
  EXPECT_NEAR(physical->GetElement(2, 3), 0.7, 1e-12);
  vtkNew<vtkMatrix4x4> world;
  interactor->GetWorldEventPose(world, pointer);
  EXPECT_NEAR(world->GetElement(0, 3), -0.1, 1e-12);
  EXPECT_NEAR(world->GetElement(1, 3), 0.05, 1e-12);
  EXPECT_NEAR(world->GetElement(2, 3), 0.1, 1e-12);
  EXPECT_NEAR(world->GetElement(0, 0), -1.0, 1e-12);  // the tracker's Rz(180)
  tracker->Detach();
}

}  // namespace
