// Navigation while head tracked: the navigate role (a 4-DOF mouse flying the camera) and the
// head role (the off-axis projection through the workbench screen) at once, on an application
// the tracker is attached to. The screen stays where it is in front of the user while the
// camera flies, so the scene behind it moves: after the camera moved by D, a world point P
// is drawn where the head sees P - D through the screen. Measured: the centroids of two small
// bright spheres (one behind the screen plane, one in front of it) against the analytic
// projection from the head through the screen plane, before and after a 1 s fly, and after
// the head moves as well. The application's own trackball likewise: after a drag turned the
// camera, P is drawn where the head sees inv(V0) V1 P (V0, V1: the camera's view transforms
// when head tracking began and now).
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include "marker_sphere.hpp"
#include "vg/vtk/vgHeadTracker.h"
#include "vg/vtk/vgInteractorStyleTracker.h"
#include "vg/vtk/vgTrackerInputSource.h"

namespace {

using Vec3 = std::array<double, 3>;

// The default workbench screen, 0.52 x 0.32 m centred on the world origin, facing +z: the
// window is the screen at 2000 px/m.
constexpr int kW = 1040;
constexpr int kH = 640;
constexpr double kScreenW = 0.52;
constexpr double kScreenH = 0.32;
// One sphere 0.2 m behind the screen plane (right half of the image), one 0.05 m in front of
// it (left half); 0.01 m radius, white, unlit.
constexpr Vec3 kBehind{0.1, 0.02, -0.2};
constexpr Vec3 kFront{-0.1, -0.03, 0.05};
constexpr std::int64_t kFrameNs = 16'666'667;

struct HeadNavigationRig {
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderWindowInteractor> interactor;
  vtkNew<vtkInteractorStyleTrackballCamera> trackball;  // the application's style
  vtkSmartPointer<vgInteractorStyleTracker> tracker;
  vgInteractorStyleTracker::Clock::time_point now{};
  std::int64_t frame{0};

  HeadNavigationRig() {
    window->SetOffScreenRendering(1);
    window->SetSize(kW, kH);
    window->AddRenderer(renderer);
    interactor->SetRenderWindow(window);
    interactor->SetInteractorStyle(trackball);
    renderer->SetBackground(0, 0, 0);
    for (const auto& c : {kBehind, kFront}) vg::vtk::test::AddMarkerSphere(renderer, c);
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetPosition(0, 0, 0.6);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 1, 0);
    window->Render();
    tracker = vtkSmartPointer<vgInteractorStyleTracker>::New();
    EXPECT_TRUE(tracker->AttachTo(interactor, renderer));
    tracker->SetStatusOverlayVisible(false);
    auto in = tracker->GetInteraction();
    in.roles.head = "head";                        // navigate: "mouse4d" (the default)
    in.tracker_to_world.rotation_deg = {0, 0, 0};  // tracker positions are world positions
    in.tracker_to_world.translation_m = {0, 0, 0};
    tracker->SetInteraction(in);
    tracker->SetClock([this] { return now; });  // the samples' time: never silent
  }
  ~HeadNavigationRig() { tracker->Detach(); }

  // The next camera frame (60 Hz): the samples that follow carry its stamp.
  void Tick() {
    ++frame;
    now += std::chrono::nanoseconds(kFrameNs);
  }
  vg::record::SampleHeader Header(const char* device) const {
    return {device, frame, frame * kFrameNs, 0};
  }
  void Head(const Vec3& p) {
    vg::record::Pose6Sample s;
    s.header = Header("head");
    s.state = vg::record::TrackingState::Tracking;
    s.position_m = p;
    s.quaternion_wxyz = std::array<double, 4>{1, 0, 0, 0};
    s.euler_deg = std::array<double, 3>{0, 0, 0};
    s.leds = 5;
    Push(s);
  }
  void Navigate(const Vec3& p) {
    vg::record::Pose4Sample s;
    s.header = Header("mouse4d");
    s.state = vg::record::TrackingState::Tracking;
    s.position_m = p;
    s.roll_deg = 0.0;
    s.leds = 4;
    Push(s);
  }
  void Push(const vg::record::Sample& s) {
    tracker->GetInputSource()->Push(s);
    tracker->ProcessInput();
  }
  Vec3 CameraPosition() {
    Vec3 p;
    renderer->GetActiveCamera()->GetPosition(p.data());
    return p;
  }
  std::vector<unsigned char> Render() {
    window->Render();
    vtkNew<vtkUnsignedCharArray> rgb;
    window->GetPixelData(0, 0, kW - 1, kH - 1, 1, rgb);
    return {rgb->GetPointer(0), rgb->GetPointer(0) + 3 * kW * kH};
  }
};

struct Pixel {
  double x{-1}, y{-1};  // column, row from the bottom; -1: nothing bright
};

// The centroid of the bright pixels within columns [x0, x1).
Pixel Centroid(const std::vector<unsigned char>& rgb, int x0, int x1) {
  double sx = 0, sy = 0, n = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = x0; x < x1; ++x) {
      if (rgb[3 * (y * kW + x)] > 128) {
        sx += x;
        sy += y;
        ++n;
      }
    }
  }
  return n > 0 ? Pixel{sx / n, sy / n} : Pixel{};
}

// Where the head at `eye` sees point q on the screen plane z = 0, in pixels (centres at
// x + 0.5), q given in the screen's frame (the view of the camera when head tracking began).
Pixel Analytic(const Vec3& eye, const Vec3& q) {
  const double f = eye[2] / (eye[2] - q[2]);
  const double xs = eye[0] + (q[0] - eye[0]) * f;
  const double ys = eye[1] + (q[1] - eye[1]) * f;
  return {(xs + kScreenW / 2) / kScreenW * kW - 0.5, (ys + kScreenH / 2) / kScreenH * kH - 0.5};
}

Vec3 Minus(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

// The world -> view transform of a camera at the given position, focal point and view up (the
// application's camera without its off-axis part).
void ViewOf(vtkCamera* camera, vtkMatrix4x4* out) {
  vtkNew<vtkCamera> plain;
  plain->SetPosition(camera->GetPosition());
  plain->SetFocalPoint(camera->GetFocalPoint());
  plain->SetViewUp(camera->GetViewUp());
  out->DeepCopy(plain->GetViewTransformMatrix());
}

// Point p in the view of the camera when head tracking began: inv(v0) v1 p.
Vec3 InFirstView(vtkMatrix4x4* v0, vtkMatrix4x4* v1, const Vec3& p) {
  vtkNew<vtkMatrix4x4> inv, m;
  vtkMatrix4x4::Invert(v0, inv);
  vtkMatrix4x4::Multiply4x4(inv, v1, m);
  double in[4] = {p[0], p[1], p[2], 1}, q[4];
  m->MultiplyPoint(in, q);
  return {q[0] / q[3], q[1] / q[3], q[2] / q[3]};
}

// Both spheres where the head sees them with the scene moved by -moved (the camera's travel).
void ExpectSpheresAt(const std::vector<unsigned char>& rgb, const Vec3& eye, const Vec3& behindQ,
                     const Vec3& frontQ, const char* when) {
  const Pixel behind = Centroid(rgb, kW / 2, kW), front = Centroid(rgb, 0, kW / 2);
  const Pixel wantBehind = Analytic(eye, behindQ);
  const Pixel wantFront = Analytic(eye, frontQ);
  // A sphere of 0.01 m radius covers 40 px or more across here: its centroid lies within a
  // few tenths of a pixel of its centre's projection (the outline's perspective asymmetry).
  constexpr double kTolerancePx = 0.5;
  EXPECT_NEAR(behind.x, wantBehind.x, kTolerancePx) << when;
  EXPECT_NEAR(behind.y, wantBehind.y, kTolerancePx) << when;
  EXPECT_NEAR(front.x, wantFront.x, kTolerancePx) << when;
  EXPECT_NEAR(front.y, wantFront.y, kTolerancePx) << when;
  std::printf(
      "%s: behind (%.2f, %.2f) px, analytic (%.2f, %.2f); in front (%.2f, %.2f) px, "
      "analytic (%.2f, %.2f)\n",
      when, behind.x, behind.y, wantBehind.x, wantBehind.y, front.x, front.y, wantFront.x,
      wantFront.y);
}

void ExpectSpheres(const std::vector<unsigned char>& rgb, const Vec3& eye, const Vec3& moved,
                   const char* when) {
  ExpectSpheresAt(rgb, eye, Minus(kBehind, moved), Minus(kFront, moved), when);
}

TEST(HeadNavigation, FlyingWhileHeadTrackedMovesTheSceneBehindTheScreen) {
  HeadNavigationRig rig;
  const Vec3 head{0.05, 0.03, 0.6};
  rig.Tick();
  rig.Head(head);
  ASSERT_TRUE(rig.renderer->GetActiveCamera()->GetUseOffAxisProjection());
  ExpectSpheres(rig.Render(), head, {0, 0, 0}, "head tracked, before the fly");
  const Vec3 start = rig.CameraPosition();

  // The 4-DOF mouse 7 cm towards the screen from neutral (0, 0, 0.6): 5 cm beyond the 2 cm dead
  // zone, times gain 2 = 0.1 m/s forward, for 60 frames after the first: the camera flies
  // 0.1 m (60 x 16.666667 ms). The head tracker keeps reporting the (still) head meanwhile.
  for (int k = 0; k <= 60; ++k) {
    rig.Tick();
    rig.Navigate({0, 0, 0.53});
    rig.Head(head);
  }
  rig.Tick();
  rig.Navigate({0, 0, 0.6});  // back at neutral: the fly stops
  const Vec3 moved = Minus(rig.CameraPosition(), start);
  EXPECT_NEAR(moved[0], 0.0, 1e-12);
  EXPECT_NEAR(moved[1], 0.0, 1e-12);
  EXPECT_NEAR(moved[2], -0.1 * 60 * kFrameNs * 1e-9, 1e-12);
  EXPECT_EQ(rig.tracker->GetRoleState("navigate"), "tracking");
  EXPECT_EQ(rig.tracker->GetRoleState("head"), "tracking");
  EXPECT_TRUE(rig.renderer->GetActiveCamera()->GetUseOffAxisProjection());
  // The scene moved 0.1 m towards the head, the screen did not: the sphere behind the screen
  // is now 0.1 m behind it, the one in front 0.15 m in front.
  ExpectSpheres(rig.Render(), head, moved, "after a 0.1 m fly");
  // The viewpoint in the world (the scenario checks' one) travelled with the camera.
  const auto viewpoint = vgHeadTracker::ViewpointOf(rig.renderer);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(viewpoint[i], head[i] + moved[i], 1e-9) << i;

  // The head still drives the projection of the navigated scene.
  const Vec3 head2{-0.06, 0.0, 0.5};
  rig.Tick();
  rig.Head(head2);
  ExpectSpheres(rig.Render(), head2, moved, "after the fly, head moved");
}

TEST(HeadNavigation, TheApplicationsTrackballWhileHeadTrackedTurnsTheSceneBehindTheScreen) {
  HeadNavigationRig rig;
  const Vec3 head{0.05, 0.03, 0.6};
  rig.Tick();
  rig.Head(head);
  vtkCamera* camera = rig.renderer->GetActiveCamera();
  vtkNew<vtkMatrix4x4> v0, v1;
  ViewOf(camera, v0);
  ExpectSpheres(rig.Render(), head, {0, 0, 0}, "head tracked, before the drag");

  // The user's trackball drag: 40 px to the right and 10 px up from the window's centre.
  vtkRenderWindowInteractor* i = rig.interactor;
  i->SetEventInformation(kW / 2, kH / 2, 0, 0);
  i->InvokeEvent(vtkCommand::LeftButtonPressEvent);
  for (int k = 1; k <= 4; ++k) {
    i->SetEventInformation(kW / 2 + 10 * k, kH / 2 + 10 * k / 4, 0, 0);
    i->InvokeEvent(vtkCommand::MouseMoveEvent);
  }
  i->InvokeEvent(vtkCommand::LeftButtonReleaseEvent);
  ViewOf(camera, v1);
  // The camera turned about its focal point (the origin), 0.6 m away as before.
  EXPECT_GT(std::abs(camera->GetPosition()[0]), 0.05);
  EXPECT_NEAR(camera->GetDistance(), 0.6, 1e-9);
  EXPECT_TRUE(camera->GetUseOffAxisProjection());
  ExpectSpheresAt(rig.Render(), head, InFirstView(v0, v1, kBehind), InFirstView(v0, v1, kFront),
                  "after the trackball drag");
}

}  // namespace
