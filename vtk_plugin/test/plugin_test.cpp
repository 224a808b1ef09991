// The plugin's classes on real VTK rendering (off-screen, under Xvfb), fed with samples
// pushed straight into the input source (the DDS path is covered by the scenario tests).
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>

#include <gtest/gtest.h>
#include <vtkActor.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTextProperty.h>
#include <vtkXMLPolyDataWriter.h>

#include "vg/scene/scene_loader.hpp"
#include "vg/vtk/vgHeadTracker.h"
#include "vg/vtk/vgInteractorStyleTracker.h"
#include "vg/vtk/vgLaserSelector.h"
#include "vg/vtk/vgManipulator.h"
#include "vg/vtk/vgSceneView.h"
#include "vg/vtk/vgTrackerInputSource.h"
#include "vg/vtk/vgTrackerMath.h"

namespace {

using vg::record::TrackingState;

std::filesystem::path ScenesDir() { return VG_SCENES_DIR; }

struct Rig {
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderWindowInteractor> interactor;
  vtkNew<vgSceneView> view;
  vtkNew<vgInteractorStyleTracker> style;
  std::int64_t frame{0};

  explicit Rig(const std::string& sceneFile) {
    window->SetOffScreenRendering(1);
    window->SetSize(512, 384);
    window->AddRenderer(renderer);
    interactor->SetRenderWindow(window);
    const auto scene = vg::scene::load_scene(ScenesDir() / sceneFile);
    view->Build(scene, renderer);
    style->SetInteraction(scene.interaction);
    style->SetSceneView(view);
    interactor->SetInteractorStyle(style);
    window->Render();
  }
  vg::record::SampleHeader Header(const std::string& device) {
    vg::record::SampleHeader h;
    h.device = device;
    h.frame = ++frame;
    h.capture_ns = frame * 16'666'667;
    return h;
  }
  // A 6-DOF pose of `device` that puts the hand at `world` (default tracker-to-world).
  void Hand(const std::string& device, const vg::vtk::Vec3& world) {
    vg::record::Pose6Sample s;
    s.header = Header(device);
    s.state = TrackingState::Tracking;
    // Inverse of the default transform: p_cam = Rz(180) (p_world - t), t = (0, 0, -0.6).
    s.position_m = std::array<double, 3>{-world[0], -world[1], world[2] + 0.6};
    s.quaternion_wxyz = std::array<double, 4>{1, 0, 0, 0};
    s.euler_deg = std::array<double, 3>{0, 0, 0};
    s.leds = 5;
    s.reproj_px = 0.1;
    Push(s);
  }
  void Lost(const std::string& device) {
    vg::record::Pose6Sample s;
    s.header = Header(device);
    s.state = TrackingState::Lost;
    Push(s);
  }
  void Trigger(const std::string& device, bool pressed) {
    vg::record::TriggerSample t;
    t.header = Header(device);
    t.pressed = pressed;
    Push(t);
  }
  void Push(const vg::record::Sample& s) {
    style->GetInputSource()->Push(s);
    style->ProcessInput();
  }
  vg::vtk::Vec3 Position(const std::string& name) {
    return vg::vtk::TranslationOf(view->FindActor(name)->GetUserMatrix());
  }
};

// The screen pixel (top-left origin, 1024 x 768 on the rig's 512 x 384 window) of an actor's
// centre.
std::array<double, 2> ScreenPxOf(Rig& rig, const std::string& name) {
  const double* c = rig.view->FindActor(name)->GetCenter();
  rig.renderer->SetWorldPoint(c[0], c[1], c[2], 1);
  rig.renderer->WorldToDisplay();
  double d[3];
  rig.renderer->GetDisplayPoint(d);
  return {d[0] / 512 * 1024, (384 - d[1]) / 384 * 768};
}

vg::record::CursorSample Cursor(std::int64_t frame, std::optional<std::array<double, 2>> px) {
  vg::record::CursorSample s;
  s.header.device = "laser";
  s.header.frame = frame;
  s.header.capture_ns = frame * 16'666'667;
  s.visible = px.has_value();
  if (px) {
    s.screen_px = *px;
    s.normalised = std::array<double, 2>{(*px)[0] / 1024, (*px)[1] / 768};
  }
  return s;
}

double Distance(const vg::vtk::Vec3& a, const vg::vtk::Vec3& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

TEST(SceneView, BuildsTheLabBench) {
  Rig rig("lab-bench.json");
  EXPECT_EQ(rig.view->GetObjectNames().size(), 8u);
  ASSERT_NE(rig.view->FindActor("tetrahedron"), nullptr);
  EXPECT_FALSE(rig.view->IsPickable(rig.view->FindActor("bench")));
  EXPECT_EQ(rig.view->GetPickableActors().size(), 7u);
  const auto p = rig.Position("red-cube");
  EXPECT_NEAR(p[0], -0.20, 1e-12);
  EXPECT_NEAR(p[2], 0.05, 1e-12);
  EXPECT_EQ(rig.view->NameOf(rig.view->FindActor("pyramid")), "pyramid");
}

TEST(SceneView, MeshThatDoesNotParseIsReported) {
  const auto dir = std::filesystem::temp_directory_path() / "vg_plugin_test";
  std::filesystem::create_directories(dir);
  for (const char* name : {"broken.stl", "broken.ply", "broken.obj", "broken.vtp"}) {
    std::ofstream(dir / name) << "this is not a mesh\n";
    vg::scene::Scene scene;
    vg::scene::Object o;
    o.name = "m";
    o.shape = vg::scene::Shape::Mesh;
    o.mesh = dir / name;
    scene.objects.push_back(o);
    vtkNew<vtkRenderer> renderer;
    vtkNew<vgSceneView> view;
    try {
      view->Build(scene, renderer);
      ADD_FAILURE() << name << " was accepted";
    } catch (const vg::vtk::SceneError& e) {
      EXPECT_NE(std::string(e.what()).find("object \"m\""), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  }
  std::filesystem::remove_all(dir);
}

TEST(SceneView, LoadsAValidVtpMesh) {
  const auto dir = std::filesystem::temp_directory_path() / "vg_plugin_test_vtp";
  std::filesystem::create_directories(dir);
  vtkNew<vtkSphereSource> sphere;
  sphere->Update();
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetFileName((dir / "ball.vtp").c_str());
  writer->SetInputData(sphere->GetOutput());
  ASSERT_EQ(writer->Write(), 1);
  vg::scene::Scene scene;
  vg::scene::Object o;
  o.name = "ball";
  o.shape = vg::scene::Shape::Mesh;
  o.mesh = dir / "ball.vtp";
  scene.objects.push_back(o);
  vtkNew<vtkRenderer> renderer;
  vtkNew<vgSceneView> view;
  view->Build(scene, renderer);
  ASSERT_NE(view->FindActor("ball"), nullptr);
  EXPECT_EQ(view->FindActor("ball")->GetMapper()->GetInput()->GetNumberOfPoints(),
            sphere->GetOutput()->GetNumberOfPoints());
  std::filesystem::remove_all(dir);
}

TEST(Manipulation, GrabMoveRelease) {
  Rig rig("lab-bench.json");
  vtkNew<vtkCallbackCommand> observer;
  int seen = 0;
  observer->SetClientData(&seen);
  observer->SetCallback(
      [](vtkObject*, unsigned long, void* client, void*) { ++*static_cast<int*>(client); });
  rig.interactor->AddObserver(vtkCommand::Move3DEvent, observer);

  const auto start = rig.Position("red-cube");
  rig.Hand("mouse6d", start);
  rig.Trigger("mouse6d", true);
  EXPECT_EQ(rig.view->GetGrabbed(), rig.view->FindActor("red-cube"));
  rig.Hand("mouse6d", {start[0] + 0.10, start[1] + 0.05, start[2]});
  auto moved = rig.Position("red-cube");
  EXPECT_NEAR(moved[0], start[0] + 0.10, 1e-9);
  EXPECT_NEAR(moved[1], start[1] + 0.05, 1e-9);
  rig.Trigger("mouse6d", false);
  EXPECT_EQ(rig.view->GetGrabbed(), nullptr);
  rig.Hand("mouse6d", {0.3, 0.2, 0.1});
  EXPECT_LT(Distance(rig.Position("red-cube"), moved), 1e-12);  // released: stays
  // The poses went through the interactor as VTK 3-D events.
  EXPECT_EQ(seen, 3);
  EXPECT_EQ(rig.style->GetMove3DEventCount(), 3u);
  EXPECT_EQ(rig.style->GetSelect3DEventCount(), 2u);
}

TEST(Manipulation, PressFarFromEverythingGrabsNothing) {
  Rig rig("lab-bench.json");
  rig.Hand("mouse6d", {0.0, 0.25, 0.3});
  rig.Trigger("mouse6d", true);
  EXPECT_EQ(rig.view->GetGrabbed(), nullptr);
}

TEST(Manipulation, TrackerLossHoldsAndResumesWithoutAJump) {
  Rig rig("lab-bench.json");
  const auto start = rig.Position("blue-sphere");
  rig.Hand("mouse6d", start);
  rig.Trigger("mouse6d", true);
  rig.Hand("mouse6d", {start[0] + 0.05, start[1], start[2]});
  rig.Lost("mouse6d");
  EXPECT_EQ(rig.style->GetRoleState("manipulate"), "lost");
  EXPECT_NE(rig.style->GetStatusText().find("holding last state"), std::string::npos);
  const auto held = rig.Position("blue-sphere");
  EXPECT_NEAR(held[0], start[0] + 0.05, 1e-9);
  // Tracking resumes with the hand elsewhere: the object stays, then follows from there.
  rig.Hand("mouse6d", {0.2, 0.1, 0.0});
  EXPECT_EQ(rig.style->GetRoleState("manipulate"), "tracking");
  EXPECT_LT(Distance(rig.Position("blue-sphere"), held), 1e-9);
  rig.Hand("mouse6d", {0.2, 0.13, 0.0});
  EXPECT_NEAR(rig.Position("blue-sphere")[1], held[1] + 0.03, 1e-9);
  EXPECT_EQ(rig.style->GetLostEpisodes("manipulate"), 1u);
}

TEST(Manipulation, AGoneTrackerMarksOnlyTheRolesOfItsDevice) {
  Rig rig("lab-bench.json");  // manipulate: mouse6d, navigate: mouse4d
  const auto start = rig.Position("blue-sphere");
  vg::record::Pose4Sample nav;
  nav.header = rig.Header("mouse4d");
  nav.state = TrackingState::Tracking;
  nav.position_m = std::array<double, 3>{0, 0, 1};
  nav.roll_deg = 0;
  nav.leds = 2;
  rig.Push(nav);
  rig.Hand("mouse6d", start);
  rig.Trigger("mouse6d", true);
  ASSERT_EQ(rig.style->GetRoleState("navigate"), "tracking");
  ASSERT_EQ(rig.style->GetRoleState("manipulate"), "tracking");

  rig.style->GetInputSource()->MarkGone("mouse4d");  // what DDS reports for a killed tracker
  rig.style->ProcessInput();
  EXPECT_EQ(rig.style->GetRoleState("navigate"), "lost");
  EXPECT_EQ(rig.style->GetRoleState("manipulate"), "tracking");
  EXPECT_EQ(rig.style->GetInputSource()->GetStats().devices_gone, 1u);
  EXPECT_NE(rig.style->GetStatusText().find("navigate (mouse4d): lost"), std::string::npos)
      << rig.style->GetStatusText();
  // The other tracker's hand still moves the grabbed sphere.
  rig.Hand("mouse6d", {start[0] + 0.04, start[1], start[2]});
  EXPECT_NEAR(rig.Position("blue-sphere")[0], start[0] + 0.04, 1e-9);

  nav.header = rig.Header("mouse4d");  // a new tracker for mouse4d
  rig.Push(nav);
  EXPECT_EQ(rig.style->GetRoleState("navigate"), "tracking");
  EXPECT_EQ(rig.style->GetLostEpisodes("navigate"), 1u);
  EXPECT_EQ(rig.style->GetLostEpisodes("manipulate"), 0u);
}

TEST(Manipulation, BadSamplesAreDroppedAndCounted) {
  Rig rig("lab-bench.json");
  const auto start = rig.Position("red-cube");
  rig.Hand("mouse6d", start);
  rig.Trigger("mouse6d", true);
  vg::record::Pose6Sample bad;
  bad.header = rig.Header("mouse6d");
  bad.state = TrackingState::Tracking;
  bad.position_m = std::array<double, 3>{std::numeric_limits<double>::quiet_NaN(), 0, 0.5};
  bad.quaternion_wxyz = std::array<double, 4>{1, 0, 0, 0};
  bad.euler_deg = std::array<double, 3>{0, 0, 0};
  rig.Push(bad);
  bad.position_m = std::array<double, 3>{0, 0, 250.0};  // 250 m from the camera
  rig.Push(bad);
  EXPECT_EQ(rig.style->GetDroppedCount(), 2u);
  EXPECT_LT(Distance(rig.Position("red-cube"), start), 1e-12);
  EXPECT_NE(rig.style->GetStatusText().find("dropped 2"), std::string::npos)
      << rig.style->GetStatusText();
}

// The plain-argument push (the Python module's): a JSONL line moves the hand as the same
// sample pushed as a struct does; a line that is not a sample, or breaks the record contract,
// is refused with its reason and pushes nothing.
TEST(InputSource, PushJsonLineFeedsASampleAndRefusesBadLines) {
  Rig rig("lab-bench.json");
  vgTrackerInputSource* source = rig.style->GetInputSource();
  ASSERT_TRUE(source->PushJsonLine(
      R"({"topic":"pose6","frame":1,"stamp_ns":16666667,"device":"mouse6d","state":"tracking",)"
      R"("position_m":[-0.1,-0.05,0.7],"quaternion_wxyz":[1,0,0,0],"euler_deg":[0,0,0],"leds":5})"))
      << source->GetLastError();
  EXPECT_EQ(rig.style->ProcessInput(), 1);
  const auto hand =
      vg::vtk::TranslationOf(rig.style->GetManipulator()->GetCursorActor()->GetUserMatrix());
  EXPECT_LT(Distance(hand, {0.1, 0.05, 0.1}), 1e-12);  // the default tracker-to-world
  EXPECT_FALSE(source->PushJsonLine("{\"topic\":\"pose6\""));
  EXPECT_NE(source->GetLastError().find("not a sample line"), std::string::npos)
      << source->GetLastError();
  EXPECT_FALSE(source->PushJsonLine(
      R"({"topic":"pose6","frame":2,"stamp_ns":33333333,"device":"mouse6d","state":"tracking",)"
      R"("position_m":[0,0,0.7],"quaternion_wxyz":[2,0,0,0],"euler_deg":[0,0,0],"leds":5})"));
  EXPECT_NE(source->GetLastError().find("quaternion_wxyz"), std::string::npos)
      << source->GetLastError();
  EXPECT_FALSE(source->PushJsonLine(nullptr));
  EXPECT_EQ(source->GetReceivedCount(), 1u);
  EXPECT_EQ(rig.style->ProcessInput(), 0);
}

TEST(Navigation, FlyHasDeadZoneGainAndSpeedLimit) {
  Rig rig("lab-bench.json");
  vtkCamera* camera = rig.renderer->GetActiveCamera();
  double before[3];
  camera->GetPosition(before);
  const auto pose4 = [&](double x_cam, double z_cam) {
    vg::record::Pose4Sample s;
    s.header = rig.Header("mouse4d");
    s.state = TrackingState::Tracking;
    s.position_m = std::array<double, 3>{x_cam, 0.0, z_cam};
    s.roll_deg = 0.0;
    s.leds = 2;
    rig.Push(s);
  };
  // Inside the dead zone (1 cm from neutral): nothing moves.
  for (int i = 0; i < 30; ++i) pose4(0.01, 0.6);
  double after[3];
  camera->GetPosition(after);
  EXPECT_NEAR(std::hypot(after[0] - before[0], after[1] - before[1], after[2] - before[2]), 0,
              1e-12);
  // Hand 12 cm to the user's left of neutral (camera +x): 0.1 m beyond the dead zone, gain 2
  // = 0.2 m/s to the left for 60 frames of 1/60 s.
  for (int i = 0; i < 61; ++i) pose4(0.12, 0.6);
  camera->GetPosition(before);
  EXPECT_NEAR(before[0] - after[0], -0.2, 0.01);
  // Far out: the 0.5 m/s speed limit holds.
  for (int i = 0; i < 61; ++i) pose4(0.0, 0.1);
  camera->GetPosition(after);
  EXPECT_NEAR(std::hypot(after[0] - before[0], after[1] - before[1], after[2] - before[2]), 0.5,
              0.02);
}

TEST(Navigation, GrabTheWorldMovesTheCameraAgainstTheHand) {
  Rig rig("lab-bench.json");
  auto in = rig.style->GetInteraction();
  in.navigation.mode = vg::scene::NavigationMode::GrabWorld;
  in.navigation.gain = 1.0;
  in.navigation.max_speed_mps = 10.0;
  rig.style->SetInteraction(in);
  vtkCamera* camera = rig.renderer->GetActiveCamera();
  double before[3];
  camera->GetPosition(before);
  const auto pose4 = [&](double x_cam) {
    vg::record::Pose4Sample s;
    s.header = rig.Header("mouse4d");
    s.state = TrackingState::Tracking;
    s.position_m = std::array<double, 3>{x_cam, 0.0, 0.6};
    s.roll_deg = 0.0;
    s.leds = 2;
    rig.Push(s);
  };
  // The hand moves 10 cm to the user's right (camera -x) in 10 steps: the world follows it,
  // so the camera moves 10 cm to the left.
  for (int i = 0; i <= 10; ++i) pose4(-0.01 * i);
  double after[3];
  camera->GetPosition(after);
  EXPECT_NEAR(after[0] - before[0], -0.10, 1e-9);
  EXPECT_NEAR(after[1] - before[1], 0.0, 1e-9);
  // Speed limit: 0.5 m/s allows 0.5/60 m per 1/60 s frame; a 10 cm jump is clamped.
  in.navigation.max_speed_mps = 0.5;
  rig.style->SetInteraction(in);
  pose4(-0.10);
  pose4(-0.20);
  camera->GetPosition(before);
  EXPECT_NEAR(before[0] - after[0], -0.5 / 60.0, 1e-6);
}

TEST(Laser, HoverSelectDragAndCalibrationImage) {
  Rig rig("presentation-screen.json");
  vgLaserSelector* laser = rig.style->GetLaserSelector();
  EXPECT_TRUE(laser->IsCalibrationImageShown());
  vg::record::ScreenSample screen;
  screen.header = rig.Header("laser");
  screen.homography = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  screen.camera_width = 640;
  screen.camera_height = 480;
  rig.Push(screen);
  EXPECT_FALSE(laser->IsCalibrationImageShown());
  rig.window->Render();
  vtkActor* next = rig.view->FindActor("button-next");
  const auto [x, y] = ScreenPxOf(rig, "button-next");
  const auto cursor = [&](double cx, double cy) {
    rig.Push(Cursor(++rig.frame, std::array<double, 2>{cx, cy}));
  };
  cursor(x, y);
  EXPECT_EQ(rig.view->GetHovered(), next);
  EXPECT_EQ(rig.view->GetSelected(), nullptr);
  const auto labelGrey = [&](const char* name) {
    return rig.view->GetLabel(rig.view->FindActor(name))->GetTextProperty()->GetColor()[0];
  };
  EXPECT_EQ(labelGrey("button-prev"), 1.0);  // white on the object's own colour
  EXPECT_LT(labelGrey("button-next"), 0.2);  // dark on the hover tint
  rig.Trigger("laser", true);
  EXPECT_EQ(rig.view->GetSelected(), next);
  const double x0 = vg::vtk::TranslationOf(next->GetUserMatrix())[0];
  cursor(x - 128, y);  // an eighth of the screen to the left: 0.4 m on the 3.2 m screen
  EXPECT_NEAR(vg::vtk::TranslationOf(next->GetUserMatrix())[0], x0 - 0.4, 0.01);
  rig.Trigger("laser", false);
  cursor(10, 10);
  EXPECT_EQ(rig.view->GetHovered(), nullptr);
  EXPECT_EQ(rig.view->GetSelected(), next);  // the selection stays
  EXPECT_LT(labelGrey("button-next"), 0.2);  // and its label reads on the selection's glow
}

TEST(Laser, DwellClicks) {
  Rig rig("presentation-screen.json");
  rig.window->Render();
  const auto [x, y] = ScreenPxOf(rig, "marker");
  for (int i = 0; i < 70; ++i) {  // 70 frames of 1/60 s: more than the 1 s dwell
    rig.Push(Cursor(++rig.frame, std::array<double, 2>{x + (i % 3), y}));
  }
  EXPECT_EQ(rig.view->GetSelected(), rig.view->FindActor("marker"));
  EXPECT_EQ(rig.style->GetLaserSelector()->GetClickCount(), 1);
}

// The tracker's blink click is a press on the frame where the spot comes back. The render
// thread may drain after the next frame's cursor has arrived too: the press still acts where the
// spot came back, not where the cursor was before (nowhere) nor after. The spot's jitter while
// pressed (within the dwell radius, 12 px) does not drag the button.
TEST(Laser, ABlinkClickSelectsWhereTheSpotCameBackThoughANewerCursorWaits) {
  Rig rig("presentation-screen.json");
  rig.window->Render();
  const auto play = ScreenPxOf(rig, "button-play");
  const auto next = ScreenPxOf(rig, "button-next");
  rig.Push(Cursor(10, play));
  rig.Push(Cursor(11, std::nullopt));  // the spot is gone
  EXPECT_EQ(rig.view->GetHovered(), nullptr);
  vg::record::TriggerSample press;
  press.header = Cursor(12, next).header;
  press.pressed = true;
  const vg::vtk::Vec3 before = rig.Position("button-next");
  auto* source = rig.style->GetInputSource();
  source->Push(Cursor(12, next));  // back, on button-next
  source->Push(press);
  source->Push(Cursor(13, std::array<double, 2>{next[0] + 2, next[1]}));
  rig.style->ProcessInput();
  EXPECT_EQ(rig.view->GetSelected(), rig.view->FindActor("button-next"));
  EXPECT_EQ(rig.style->GetLaserSelector()->GetClickCount(), 1);
  EXPECT_FALSE(rig.style->GetLaserSelector()->IsDragging());
  EXPECT_EQ(Distance(rig.Position("button-next"), before), 0.0);
  rig.Push(Cursor(14, std::array<double, 2>{next[0] + 40, next[1]}));  // out of the radius
  EXPECT_TRUE(rig.style->GetLaserSelector()->IsDragging());
  EXPECT_GT(Distance(rig.Position("button-next"), before), 0.1);  // 40 px: 0.125 m
}

TEST(HeadTracking, HeadPoseDrivesAnOffAxisProjection) {
  Rig rig("lab-bench.json");
  auto in = rig.style->GetInteraction();
  in.roles.head = "head";
  rig.style->SetInteraction(in);
  rig.Hand("head", {0.0, 0.1, 0.9});
  vtkCamera* camera = rig.renderer->GetActiveCamera();
  EXPECT_TRUE(camera->GetUseOffAxisProjection());
  const auto eye = vgHeadTracker::ViewpointOf(rig.renderer);
  EXPECT_NEAR(eye[1], 0.1, 1e-9);
  EXPECT_NEAR(eye[2], 0.9, 1e-9);
  // The screen plane maps onto the whole viewport wherever the eye is: its corners land on
  // the corners of the normalised device coordinates.
  const auto corners = rig.style->GetHeadTracker()->GetScreenCorners();
  const auto ndc = [&](const std::array<double, 3>& p) {
    rig.renderer->SetWorldPoint(p[0], p[1], p[2], 1);
    rig.renderer->WorldToView();
    double v[3];
    rig.renderer->GetViewPoint(v);
    return std::array<double, 2>{v[0], v[1]};
  };
  EXPECT_NEAR(ndc(corners[0])[0], -1, 1e-6);
  EXPECT_NEAR(ndc(corners[0])[1], -1, 1e-6);
  EXPECT_NEAR(ndc(corners[2])[0], 1, 1e-6);
  EXPECT_NEAR(ndc(corners[2])[1], 1, 1e-6);
  vtkNew<vtkMatrix4x4> p1;
  p1->DeepCopy(camera->GetProjectionTransformMatrix(4.0 / 3.0, -1, 1));
  rig.Hand("head", {0.2, 0.1, 0.9});
  vtkMatrix4x4* p2 = camera->GetProjectionTransformMatrix(4.0 / 3.0, -1, 1);
  EXPECT_NEAR(ndc(corners[0])[0], -1, 1e-6);
  EXPECT_NEAR(ndc(corners[2])[1], 1, 1e-6);
  // Moving the head sideways skews the frustum (the screen stays put).
  EXPECT_GT(std::abs(p2->GetElement(0, 2) - p1->GetElement(0, 2)), 0.1);
  rig.window->Render();
}

}  // namespace
