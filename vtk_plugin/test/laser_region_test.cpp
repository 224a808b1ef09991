// The laser's screen on a part of the window (docs/vtk.md, "The screen region"): a renderer
// with a viewport of its own, and a window larger than what the projector shows.
#include <array>

#include <gtest/gtest.h>
#include <vtkActor.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkUnsignedCharArray.h>

#include "vg/scene/scene.hpp"
#include "vg/vtk/vgLaserSelector.h"
#include "vg/vtk/vgSceneView.h"

namespace {

constexpr int kWindowW = 800, kWindowH = 600;

struct Rig {
  explicit Rig(const std::array<double, 4>& viewport) {
    sphere->SetRadius(0.1);
    mapper->SetInputConnection(sphere->GetOutputPort());
    actor->SetMapper(mapper);
    renderer->AddActor(actor);
    renderer->SetViewport(viewport.data());
    window->SetOffScreenRendering(1);
    window->SetSize(kWindowW, kWindowH);
    window->AddRenderer(renderer);
    renderer->ResetCamera();
    window->Render();
    view->Adopt(renderer);
  }
  void Configure(const std::array<double, 4>& region) {
    vg::scene::Laser laser;
    laser.region = region;
    vg::scene::WorkbenchScreen screen;
    screen.width_px = 1024;
    screen.height_px = 768;
    selector->Configure(laser, screen);
    selector->SetSceneView(view);
    selector->AddToRenderer(renderer);
  }
  vtkNew<vtkSphereSource> sphere;
  vtkNew<vtkPolyDataMapper> mapper;
  vtkNew<vtkActor> actor;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderWindow> window;
  vtkNew<vgSceneView> view;
  vtkNew<vgLaserSelector> selector;
};

void ExpectDisplay(const std::array<double, 2>& got, double x, double y) {
  EXPECT_NEAR(got[0], x, 1e-9);
  EXPECT_NEAR(got[1], y, 1e-9);
}

// The right half of the window is the renderer: the screen maps onto that half, and a pick at
// the screen's centre finds the sphere at the centre of that renderer.
TEST(LaserRegion, ASubViewportGetsTheWholeScreen) {
  Rig rig({0.5, 0.0, 1.0, 1.0});
  rig.Configure({0, 0, 1, 1});
  ExpectDisplay(rig.selector->ToDisplay(0, 0), 400, 600);  // top-left of the screen
  ExpectDisplay(rig.selector->ToDisplay(1024, 768), 800, 0);
  ExpectDisplay(rig.selector->ToDisplay(512, 384), 600, 300);
  EXPECT_EQ(rig.selector->PickAt(600, 300), rig.actor.GetPointer());
  EXPECT_EQ(rig.selector->PickAt(200, 300), nullptr);  // the left half is not this renderer
}

// The window shows more than the projector: the screen is the region (0.1, 0.2)-(0.9, 0.8)
// of the viewport, and the white calibration image covers exactly that region.
TEST(LaserRegion, AWindowLargerThanTheScreen) {
  Rig rig({0, 0, 1, 1});
  rig.Configure({0.1, 0.2, 0.9, 0.8});
  ExpectDisplay(rig.selector->ToDisplay(0, 0), 80, 480);
  ExpectDisplay(rig.selector->ToDisplay(1024, 768), 720, 120);
  ExpectDisplay(rig.selector->ToDisplay(512, 384), 400, 300);
  rig.actor->VisibilityOff();
  rig.selector->SetCalibrationBeforeContact(true);
  ASSERT_TRUE(rig.selector->IsCalibrationImageShown());
  rig.window->Render();
  vtkNew<vtkUnsignedCharArray> rgb;
  rig.window->GetPixelData(0, 0, kWindowW - 1, kWindowH - 1, 1, rgb);
  const auto grey = [&](int x, int y) {  // display coordinates, bottom-left origin
    return static_cast<int>(rgb->GetValue(3 * (y * kWindowW + x)));
  };
  EXPECT_EQ(grey(400, 300), 255);  // inside the region
  EXPECT_EQ(grey(85, 125), 255);
  EXPECT_EQ(grey(715, 475), 255);
  EXPECT_EQ(grey(70, 300), 0);  // outside: the renderer's black background
  EXPECT_EQ(grey(400, 110), 0);
  EXPECT_EQ(grey(400, 490), 0);
  EXPECT_EQ(grey(730, 300), 0);
}

}  // namespace
