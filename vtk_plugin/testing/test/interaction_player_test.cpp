// The example of docs/vtk.md, "Testing your application": a plain VTK application (two
// actors, VTK's trackball style, nothing of the project's scenes) with the tracker attached,
// and a timeline in the record format played into it: the 6-DOF mouse takes the cube by its
// top face, carries it 6 cm along +x and lets go; then the device falls silent and is lost.
// Played in-process and over loopback DDS (CTest's VG_TEST_DOMAIN); the timeline's bad
// inputs are refused with their reason.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCubeSource.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>

#include "vg/vtk/vgAttach.h"
#include "vg/vtk/vgInteractionCheck.h"
#include "vg/vtk/vgInteractionGTest.h"
#include "vg/vtk/vgInteractionPlayer.h"
#include "vg/vtk/vgInteractorStyleTracker.h"
#include "vg/vtk/vgManipulator.h"
#include "vg/vtk/vgTrackerInputSource.h"

namespace {

int TestDomain() {
  const char* d = std::getenv("VG_TEST_DOMAIN");
  return d ? std::atoi(d) : VG_TEST_DOMAIN_DEFAULT;
}

struct PlainApp {
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderWindowInteractor> interactor;
  vtkNew<vtkInteractorStyleTrackballCamera> trackball;
  vtkNew<vtkCubeSource> cubeSource;
  vtkNew<vtkSphereSource> sphereSource;
  vtkNew<vtkPolyDataMapper> cubeMapper, sphereMapper;
  vtkNew<vtkActor> cube, sphere;

  PlainApp() {
    window->SetOffScreenRendering(1);
    window->SetSize(320, 240);
    window->AddRenderer(renderer);
    interactor->SetRenderWindow(window);
    interactor->SetInteractorStyle(trackball);
    cubeSource->SetXLength(0.1);
    cubeSource->SetYLength(0.1);
    cubeSource->SetZLength(0.1);
    cubeMapper->SetInputConnection(cubeSource->GetOutputPort());
    cube->SetMapper(cubeMapper);
    cube->SetPosition(0.2, 0, 0);
    sphereSource->SetRadius(0.05);
    sphereMapper->SetInputConnection(sphereSource->GetOutputPort());
    sphere->SetMapper(sphereMapper);
    sphere->SetPosition(-0.2, 0, 0);
    renderer->AddActor(cube);
    renderer->AddActor(sphere);
    renderer->GetActiveCamera()->SetPosition(0, 0, 1.5);
    renderer->ResetCameraClippingRange();
    window->Render();
  }
};

// The default tracker-to-world of the interaction block: a world point w is the camera-frame
// point (-w.x, -w.y, w.z + 0.6). The cube's top face is at world y = 0.05.
const char* const kGrabTimeline[] = {
    R"({"topic":"pose6","frame":1,"stamp_ns":1000000000,"device":"mouse6d","state":"tracking","position_m":[-0.2,-0.05,0.6],"quaternion_wxyz":[1,0,0,0],"euler_deg":[0,0,0],"leds":5,"reproj_px":0.1})",
    R"({"topic":"trigger","frame":2,"stamp_ns":1016666667,"device":"mouse6d","pressed":true})",
    R"({"topic":"pose6","frame":2,"stamp_ns":1016666667,"device":"mouse6d","state":"tracking","position_m":[-0.22,-0.05,0.6],"quaternion_wxyz":[1,0,0,0],"euler_deg":[0,0,0],"leds":5,"reproj_px":0.1})",
    R"({"topic":"pose6","frame":3,"stamp_ns":1033333333,"device":"mouse6d","state":"tracking","position_m":[-0.24,-0.05,0.6],"quaternion_wxyz":[1,0,0,0],"euler_deg":[0,0,0],"leds":5,"reproj_px":0.1})",
    R"({"topic":"pose6","frame":4,"stamp_ns":1050000000,"device":"mouse6d","state":"tracking","position_m":[-0.26,-0.05,0.6],"quaternion_wxyz":[1,0,0,0],"euler_deg":[0,0,0],"leds":5,"reproj_px":0.1})",
    R"({"topic":"trigger","frame":5,"stamp_ns":1066666667,"device":"mouse6d","pressed":false})",
    R"({"topic":"pose6","frame":5,"stamp_ns":1066666667,"device":"mouse6d","state":"tracking","position_m":[0,-0.3,0.6],"quaternion_wxyz":[1,0,0,0],"euler_deg":[0,0,0],"leds":5,"reproj_px":0.1})",
};

// Plays the grab and checks the scene at each stage.
void PlayGrab(PlainApp& app, vgInteractorStyleTracker* tracker, vgInteractionPlayer* player) {
  vtkNew<vgInteractionCheck> check;
  for (const char* line : kGrabTimeline) ASSERT_TRUE(player->AddJsonLine(line)) << line;
  ASSERT_TRUE(player->AddWait(2.0));  // silent: the device is lost after lost_after_s
  ASSERT_EQ(player->GetNumberOfSteps(), 8);

  ASSERT_TRUE(player->PlayUntil(2)) << player->GetLastError();
  EXPECT_EQ(tracker->GetManipulator()->GetGrabbed(), app.cube.Get());
  EXPECT_TRUE(vgPassed(check, check->PropAt(app.cube, 0.2, 0, 0, 1e-9)));

  ASSERT_TRUE(player->PlayUntil(6)) << player->GetLastError();
  EXPECT_EQ(tracker->GetManipulator()->GetGrabbed(), nullptr);
  EXPECT_TRUE(vgPassed(check, check->PropAt(app.cube, 0.26, 0, 0, 1e-6)));
  EXPECT_TRUE(vgPassed(check, check->PropRotation(app.cube, 0, 0, 0, 1e-6)));
  EXPECT_TRUE(vgPassed(check, check->PropAt(app.sphere, -0.2, 0, 0, 1e-9)));
  EXPECT_EQ(tracker->GetRoleState("manipulate"), "tracking");

  ASSERT_TRUE(player->PlayAll()) << player->GetLastError();
  EXPECT_EQ(player->GetPlayedSamples(), 7u);
  EXPECT_NEAR(player->GetReplayTime(), 0.0666666667 + 2.0, 1e-6);
  EXPECT_EQ(tracker->GetRoleState("manipulate"), "lost");
  EXPECT_FALSE(player->PlayNext());  // the timeline has ended
}

TEST(InteractionPlayer, PlaysATimelineIntoAPlainApplication) {
  PlainApp app;
  vtkNew<vgInteractorStyleTracker> tracker;
  ASSERT_TRUE(tracker->AttachTo(app.interactor, app.renderer));
  vtkNew<vgInteractionPlayer> player;
  player->SetTracker(tracker);
  PlayGrab(app, tracker, player);
  tracker->Detach();
  EXPECT_EQ(app.interactor->GetInteractorStyle(), app.trackball.Get());
}

TEST(InteractionPlayer, PlaysTheSameTimelineOverDds) {
  PlainApp app;
  vgInteractorStyleTracker* tracker =
      vgAttachTrackerStyle(app.interactor, app.renderer, nullptr, TestDomain());
  ASSERT_NE(tracker, nullptr);
  vtkNew<vgInteractionPlayer> player;
  player->SetTracker(tracker);
  player->SetTransportToDds(TestDomain());
  PlayGrab(app, tracker, player);
  EXPECT_EQ(tracker->GetInputSource()->GetStats().received, 7u);
  vgDetachTrackerStyle(tracker);
}

TEST(InteractionPlayer, PlaysARecordFile) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("vg_player_" + std::to_string(::getpid()) + ".jsonl");
  {
    std::ofstream out(path);
    for (const char* line : kGrabTimeline) out << line << '\n';
  }
  PlainApp app;
  vtkNew<vgInteractorStyleTracker> tracker;
  ASSERT_TRUE(tracker->AttachTo(app.interactor, app.renderer));
  vtkNew<vgInteractionPlayer> player;
  player->SetTracker(tracker);
  ASSERT_TRUE(player->LoadRecord(path.c_str())) << player->GetLastError();
  std::filesystem::remove(path);
  ASSERT_TRUE(player->PlayAll()) << player->GetLastError();
  vtkNew<vgInteractionCheck> check;
  EXPECT_TRUE(vgPassed(check, check->PropAt(app.cube, 0.26, 0, 0, 1e-6)));
  tracker->Detach();
}

TEST(InteractionPlayer, RefusesWhatIsNotATimeline) {
  vtkNew<vgInteractionPlayer> player;
  EXPECT_FALSE(player->AddJsonLine("not json"));
  EXPECT_NE(std::string(player->GetLastError()).find("not a sample line"), std::string::npos);
  EXPECT_FALSE(player->AddJsonLine(
      R"({"topic":"pose6","frame":1,"stamp_ns":1,"device":"mouse6d","state":"tracking","position_m":[0,0,0.5],"quaternion_wxyz":[2,0,0,0],"euler_deg":[0,0,0],"leds":5,"reproj_px":0.1})"));
  vg::record::Pose6Sample nan;
  nan.header = {"mouse6d", 1, 1, 0};
  nan.state = vg::record::TrackingState::Tracking;
  nan.position_m = std::array<double, 3>{std::numeric_limits<double>::quiet_NaN(), 0, 0.5};
  nan.quaternion_wxyz = std::array<double, 4>{1, 0, 0, 0};
  nan.euler_deg = std::array<double, 3>{0, 0, 0};
  nan.leds = 5;
  EXPECT_FALSE(player->AddSample(nan));
  EXPECT_NE(std::string(player->GetLastError()).find("sample refused"), std::string::npos);
  EXPECT_FALSE(player->AddWait(-1));
  EXPECT_FALSE(player->AddWait(std::numeric_limits<double>::infinity()));
  EXPECT_FALSE(player->LoadRecord("/nonexistent-dir/record.jsonl"));
  EXPECT_NE(std::string(player->GetLastError()).find("/nonexistent-dir/record.jsonl"),
            std::string::npos);
  EXPECT_EQ(player->GetNumberOfSteps(), 0);
  ASSERT_TRUE(player->AddWait(0.1));
  EXPECT_FALSE(player->PlayNext());  // no tracker
  EXPECT_NE(std::string(player->GetLastError()).find("no tracker"), std::string::npos);
  EXPECT_FALSE(player->PlayUntil(5));
}

TEST(InteractionPlayer, ReportsAStyleThatDoesNotListen) {
  PlainApp app;
  vtkNew<vgInteractorStyleTracker> tracker;  // attached without DDS
  ASSERT_TRUE(tracker->AttachTo(app.interactor, app.renderer));
  vtkNew<vgInteractionPlayer> player;
  player->SetTracker(tracker);
  player->SetTransportToDds(TestDomain());
  ASSERT_TRUE(player->AddJsonLine(kGrabTimeline[0]));
  EXPECT_FALSE(player->PlayNext());
  EXPECT_NE(std::string(player->GetLastError()).find("no reader of the tracker style"),
            std::string::npos)
      << player->GetLastError();
  EXPECT_EQ(player->GetPlayedSteps(), 0);
  tracker->Detach();
}

}  // namespace
