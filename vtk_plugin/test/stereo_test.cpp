// Head-tracked stereo: left and right images of a small bright sphere in front of the screen
// plane and one behind it, rendered off screen through vgHeadTracker in VTK's stereo types;
// the horizontal parallax measured (centroid difference, pixels) against the analytic one
// from the eye separation, head position and screen geometry. And the camera and the
// window's stereo settings come back exactly after RestoreCamera.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include "marker_sphere.hpp"
#include "vg/vtk/vgHeadTracker.h"

namespace {

using vg::scene::StereoMode;

constexpr int kW = 800;  // the window is the screen: 0.5 x 0.3 m at 1600 px/m
constexpr int kH = 480;
constexpr double kScreenW = 0.5;
constexpr double kScreenH = 0.3;
constexpr double kEyes = 0.064;
// The head (between the eyes), off the screen's centre, 0.6 m in front of it.
constexpr std::array<double, 3> kHead{0.04, 0.02, 0.6};
// A sphere 0.1 m in front of the screen plane (left), one 0.2 m behind it (right).
constexpr std::array<double, 3> kFront{-0.1, 0.0, 0.1};
constexpr std::array<double, 3> kBehind{0.12, 0.0, -0.2};

struct StereoRig {
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderWindow> window;
  vtkNew<vgHeadTracker> head;

  StereoRig() {
    window->SetOffScreenRendering(1);
    window->SetSize(kW, kH);
    window->AddRenderer(renderer);
    renderer->SetBackground(0, 0, 0);
    for (const auto& c : {kFront, kBehind}) vg::vtk::test::AddMarkerSphere(renderer, c);
    vg::scene::WorkbenchScreen screen;
    screen.width_m = kScreenW;
    screen.height_m = kScreenH;
    screen.center_m = {0, 0, 0};
    screen.rotation_deg = {0, 0, 0};
    vg::scene::TrackerToWorld identity;
    identity.rotation_deg = {0, 0, 0};
    identity.translation_m = {0, 0, 0};
    head->Configure(screen, identity);
    head->SetRenderer(renderer);
  }
  // Renders in `mode` with the head at kHead; returns the RGB image (bottom row first).
  std::vector<unsigned char> Render(StereoMode mode) {
    head->SetStereo({mode, kEyes});
    head->Update(kHead);
    window->Render();
    vtkNew<vtkUnsignedCharArray> rgb;
    window->GetPixelData(0, 0, kW - 1, kH - 1, 1, rgb);
    return {rgb->GetPointer(0), rgb->GetPointer(0) + 3 * kW * kH};
  }
};

// The centroid x of the pixels of `channel` above half intensity within columns [x0, x1) (and,
// when rowParity is 0 or 1, only the rows of that parity). -1 when none.
double CentroidX(const std::vector<unsigned char>& rgb, int channel, int x0, int x1,
                 int rowParity = -1) {
  double sum = 0, n = 0;
  for (int y = 0; y < kH; ++y) {
    if (rowParity >= 0 && y % 2 != rowParity) continue;
    for (int x = x0; x < x1; ++x) {
      if (rgb[3 * (y * kW + x) + channel] > 128) {
        sum += x;
        ++n;
      }
    }
  }
  return n > 0 ? sum / n : -1;
}

// Where an eye at `eye` sees point p on the screen plane z = 0: pixel column (centres at
// x + 0.5), for an image `width` pixels across the screen's width.
double AnalyticColumn(const std::array<double, 3>& eye, const std::array<double, 3>& p,
                      double width) {
  const double xs = eye[0] + (p[0] - eye[0]) * eye[2] / (eye[2] - p[2]);
  return (xs + kScreenW / 2) / kScreenW * width - 0.5;
}

std::array<double, 3> Eye(double side) {  // -1 left, +1 right
  return {kHead[0] + side * kEyes / 2, kHead[1], kHead[2]};
}

// Analytic parallax (right minus left), pixels, for an image `width` pixels across.
double AnalyticParallax(const std::array<double, 3>& p, double width) {
  return AnalyticColumn(Eye(+1), p, width) - AnalyticColumn(Eye(-1), p, width);
}

// One eye's image within an image: its columns [x0, x0 + width) show the whole screen.
struct EyeImage {
  int channel;        // 0 red, 1 green, 2 blue
  int x0, width;      // columns
  int rowParity{-1};  // -1 all rows, else only the rows of that parity
};

struct Columns {
  double front, behind;
};

// The two spheres' columns in an eye's image, relative to its first column.
Columns Measure(const std::vector<unsigned char>& rgb, const EyeImage& e) {
  const int mid = e.x0 + e.width / 2;  // the front sphere is left of the middle, the other right
  return {CentroidX(rgb, e.channel, e.x0, mid, e.rowParity) - e.x0,
          CentroidX(rgb, e.channel, mid, e.x0 + e.width, e.rowParity) - e.x0};
}

// Tolerances: a sphere of 0.01 m radius covers about 40 x 40 pixels; its centroid lies within
// a tenth of a pixel of the projection of its centre (the perspective shift of a sphere's
// outline is about 0.1 px at most here), so 0.5 px for a column and for a parallax covers the
// pixel coverage of the outline with room to spare.
constexpr double kColumnTolerancePx = 0.5;
constexpr double kParallaxTolerancePx = 0.5;

// Checks both eyes' images: each sphere where the analytic projection puts it, and the
// parallax crossed in front of the screen, uncrossed behind it, of the analytic size.
void ExpectStereoPair(const std::vector<unsigned char>& leftImage, const EyeImage& left,
                      const std::vector<unsigned char>& rightImage, const EyeImage& right) {
  const Columns l = Measure(leftImage, left), r = Measure(rightImage, right);
  const double w = left.width;
  EXPECT_NEAR(l.front, AnalyticColumn(Eye(-1), kFront, w), kColumnTolerancePx);
  EXPECT_NEAR(r.front, AnalyticColumn(Eye(+1), kFront, w), kColumnTolerancePx);
  EXPECT_NEAR(l.behind, AnalyticColumn(Eye(-1), kBehind, w), kColumnTolerancePx);
  EXPECT_NEAR(r.behind, AnalyticColumn(Eye(+1), kBehind, w), kColumnTolerancePx);
  const double front = r.front - l.front, behind = r.behind - l.behind;
  EXPECT_LT(front, 0);   // crossed
  EXPECT_GT(behind, 0);  // uncrossed
  EXPECT_NEAR(front, AnalyticParallax(kFront, w), kParallaxTolerancePx);
  EXPECT_NEAR(behind, AnalyticParallax(kBehind, w), kParallaxTolerancePx);
  std::printf(
      "parallax (%d px across the screen): front %.3f px (analytic %.3f), behind %.3f px "
      "(analytic %.3f)\n",
      left.width, front, AnalyticParallax(kFront, w), behind, AnalyticParallax(kBehind, w));
}

// With VG_STEREO_PAIR_DIR set, the left and right images go there as PNG (docs/vtk.md shows
// them).
void WritePair(const std::vector<unsigned char>& left, const std::vector<unsigned char>& right) {
  const char* dir = std::getenv("VG_STEREO_PAIR_DIR");
  if (!dir) return;
  for (const auto& [name, rgb] :
       {std::pair{"stereo-left.png", &left}, {"stereo-right.png", &right}}) {
    vtkNew<vtkImageData> image;
    image->SetDimensions(kW, kH, 1);
    image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
    std::copy(rgb->begin(), rgb->end(), static_cast<unsigned char*>(image->GetScalarPointer()));
    vtkNew<vtkPNGWriter> writer;
    writer->SetInputData(image);
    writer->SetFileName((std::string(dir) + "/" + name).c_str());
    writer->Write();
  }
}

TEST(Stereo, LeftAndRightEyeImagesHaveTheAnalyticParallax) {
  StereoRig rig;
  // Analytic, 800 px across 0.5 m: in front -0.064 * 0.1 / 0.5 m = -20.48 px, behind
  // 0.064 * 0.2 / 0.8 m = +25.6 px.
  EXPECT_NEAR(AnalyticParallax(kFront, kW), -20.48, 1e-9);
  EXPECT_NEAR(AnalyticParallax(kBehind, kW), 25.6, 1e-9);
  const auto left = rig.Render(StereoMode::Left);
  ASSERT_TRUE(rig.head->IsStereoActive());
  EXPECT_EQ(rig.window->GetStereoType(), VTK_STEREO_LEFT);
  const auto right = rig.Render(StereoMode::Right);
  EXPECT_EQ(rig.window->GetStereoType(), VTK_STEREO_RIGHT);
  ExpectStereoPair(left, {0, 0, kW}, right, {0, 0, kW});
  WritePair(left, right);
}

TEST(Stereo, TheApplicationsCameraIsKeptAndDoesNotChangeTheFirstView) {
  for (const double distance : {2.5, 0.4}) {  // VTK shrinks the eyes' offset under 1
    StereoRig rig;
    vtkCamera* camera = rig.renderer->GetActiveCamera();
    camera->SetFocalPoint(0.1, 0.2, -0.4);
    camera->SetPosition(0.1 + 0.6 * distance, 0.2, -0.4 + 0.8 * distance);
    camera->SetViewUp(0.0, 0.8, 0.6);
    camera->SetViewAngle(41.5);
    double position[3], focal[3], up[3];
    camera->GetPosition(position);
    camera->GetFocalPoint(focal);
    camera->GetViewUp(up);
    const auto left = rig.Render(StereoMode::Left);
    const auto right = rig.Render(StereoMode::Right);
    ExpectStereoPair(left, {0, 0, kW}, right, {0, 0, kW});
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(camera->GetPosition()[k], position[k]);
      EXPECT_EQ(camera->GetFocalPoint()[k], focal[k]);
      EXPECT_EQ(camera->GetViewUp()[k], up[k]);
    }
    EXPECT_EQ(camera->GetViewAngle(), 41.5);
    const auto eye = vgHeadTracker::ViewpointOf(rig.renderer);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(eye[k], kHead[k], 1e-9);
  }
}

TEST(Stereo, SplitViewportAnaglyphAndInterlacedCarryBothEyes) {
  StereoRig rig;
  // Split horizontally: the left eye in the left half, squeezed to 400 px across the screen.
  const auto split = rig.Render(StereoMode::SplitViewportHorizontal);
  ASSERT_TRUE(rig.head->IsStereoActive());
  ExpectStereoPair(split, {0, 0, kW / 2}, split, {0, kW / 2, kW / 2});
  // Anaglyph: the left eye in red, the right eye in green and blue.
  const auto anaglyph = rig.Render(StereoMode::Anaglyph);
  ExpectStereoPair(anaglyph, {0, 0, kW}, anaglyph, {1, 0, kW});
  ExpectStereoPair(anaglyph, {0, 0, kW}, anaglyph, {2, 0, kW});
  // Interlaced: the left eye on the even rows (from the bottom), the right eye on the odd.
  const auto interlaced = rig.Render(StereoMode::Interlaced);
  ExpectStereoPair(interlaced, {0, 0, kW, 0}, interlaced, {0, 0, kW, 1});
}

TEST(Stereo, MonoAndCrystalEyesWithoutAStereoVisualShowOneImageFromBetweenTheEyes) {
  StereoRig rig;
  for (StereoMode mode : {StereoMode::Off, StereoMode::CrystalEyes}) {
    // Xvfb has no quad-buffered visual: crystal eyes falls back to mono (with a warning).
    const auto image = rig.Render(mode);
    EXPECT_FALSE(rig.head->IsStereoActive());
    EXPECT_EQ(rig.window->GetStereoRender(), 0);
    EXPECT_EQ(rig.renderer->GetActiveCamera()->GetEyeSeparation(), 0.0);
    const Columns c = Measure(image, {0, 0, kW});
    EXPECT_NEAR(c.front, AnalyticColumn(kHead, kFront, kW), kColumnTolerancePx);
    EXPECT_NEAR(c.behind, AnalyticColumn(kHead, kBehind, kW), kColumnTolerancePx);
  }
}

TEST(Stereo, RestoreGivesTheCameraAndTheWindowsStereoBackExactly) {
  StereoRig rig;
  vtkCamera* camera = rig.renderer->GetActiveCamera();
  camera->SetPosition(0.3, -1.2, 2.5);
  camera->SetFocalPoint(0.1, 0.2, -0.4);
  camera->SetViewUp(0.1, 0.9, 0.2);
  camera->SetViewAngle(41.5);
  camera->SetEyeSeparation(0.07);
  rig.window->SetStereoType(VTK_STEREO_RED_BLUE);
  rig.window->SetStereoRender(0);
  double position[3], focal[3], up[3];
  camera->GetPosition(position);
  camera->GetFocalPoint(focal);
  camera->GetViewUp(up);
  vtkNew<vtkMatrix4x4> eyeMatrix;
  eyeMatrix->DeepCopy(camera->GetEyeTransformMatrix());

  rig.Render(StereoMode::Anaglyph);
  ASSERT_TRUE(rig.head->IsStereoActive());
  EXPECT_TRUE(camera->GetUseOffAxisProjection());
  EXPECT_EQ(rig.window->GetStereoRender(), 1);
  EXPECT_EQ(rig.window->GetStereoType(), VTK_STEREO_ANAGLYPH);
  EXPECT_DOUBLE_EQ(camera->GetEyeSeparation(), vgHeadTracker::kCameraEyeSeparationScale * kEyes);
  rig.head->RestoreCamera();
  const auto same3 = [](const double* a, const double* b) {
    return a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
  };
  EXPECT_TRUE(same3(camera->GetPosition(), position));
  EXPECT_TRUE(same3(camera->GetFocalPoint(), focal));
  EXPECT_TRUE(same3(camera->GetViewUp(), up));
  EXPECT_EQ(camera->GetViewAngle(), 41.5);
  EXPECT_EQ(camera->GetEyeSeparation(), 0.07);
  EXPECT_FALSE(camera->GetUseOffAxisProjection());
  for (int i = 0; i < 16; ++i) {
    EXPECT_EQ(camera->GetEyeTransformMatrix()->GetData()[i], eyeMatrix->GetData()[i]) << i;
  }
  EXPECT_EQ(rig.window->GetStereoRender(), 0);
  EXPECT_EQ(rig.window->GetStereoType(), VTK_STEREO_RED_BLUE);
  EXPECT_FALSE(rig.head->IsStereoActive());
}

}  // namespace
