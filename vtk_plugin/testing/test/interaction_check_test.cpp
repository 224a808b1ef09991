// vgInteractionCheck: each check passes and fails where it should, and says what it found.
#include <filesystem>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>
#include <vtkActor.h>
#include <vtkCubeSource.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include "vg/vtk/vgInteractionCheck.h"

namespace {

bool Has(const char* text, const std::string& part) {
  return std::string(text).find(part) != std::string::npos;
}

TEST(InteractionCheck, PropAtMeasuresTheWholeMatrix) {
  vtkNew<vtkActor> actor;
  actor->SetPosition(0.1, 0.2, 0.3);
  vtkNew<vgInteractionCheck> check;
  EXPECT_TRUE(check->PropAt(actor, 0.1, 0.2, 0.3, 1e-9)) << check->GetDetail();
  EXPECT_FALSE(check->PropAt(actor, 0.1, 0.2, 0.31, 0.005));
  EXPECT_TRUE(Has(check->GetDetail(), "10 mm from")) << check->GetDetail();
  EXPECT_FALSE(check->PropAt(nullptr, 0, 0, 0, 1));
  EXPECT_TRUE(Has(check->GetDetail(), "no prop"));
}

TEST(InteractionCheck, PropRotationComparesWithEulerAngles) {
  vtkNew<vtkActor> actor;
  actor->RotateZ(30);  // VTK: Rz(30) = Rx(0) Ry(0) Rz(30)
  vtkNew<vgInteractionCheck> check;
  EXPECT_TRUE(check->PropRotation(actor, 0, 0, 30, 1e-6)) << check->GetDetail();
  EXPECT_FALSE(check->PropRotation(actor, 0, 0, 25, 1.0));
  EXPECT_TRUE(Has(check->GetDetail(), "5 deg from")) << check->GetDetail();
}

TEST(InteractionCheck, ScreenshotAgainstAReference) {
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(160, 120);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  vtkNew<vtkCubeSource> source;
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  renderer->AddActor(actor);
  renderer->ResetCamera();
  const auto dir =
      std::filesystem::temp_directory_path() / ("vg_check_" + std::to_string(::getpid()));
  const std::string reference = (dir / "cube.png").string();

  vtkNew<vgInteractionCheck> check;
  EXPECT_FALSE(check->Screenshot(window, reference.c_str()));
  EXPECT_TRUE(Has(check->GetDetail(), "does not exist")) << check->GetDetail();
  check->SetUpdateReferences(true);
  EXPECT_TRUE(check->Screenshot(window, reference.c_str()));
  check->SetUpdateReferences(false);
  EXPECT_TRUE(check->Screenshot(window, reference.c_str())) << check->GetDetail();
  EXPECT_TRUE(Has(check->GetDetail(), "mean error 0 ")) << check->GetDetail();

  actor->SetPosition(0.6, 0, 0);  // the cube moves half out of the picture
  check->SetActualImageDirectory((dir / "actual").c_str());
  EXPECT_FALSE(check->Screenshot(window, reference.c_str()));
  EXPECT_TRUE(Has(check->GetDetail(), "actual image written to")) << check->GetDetail();
  EXPECT_TRUE(std::filesystem::exists(dir / "actual" / "cube.png"));

  window->SetSize(80, 60);
  EXPECT_FALSE(check->Screenshot(window, reference.c_str()));
  EXPECT_TRUE(Has(check->GetDetail(), "size or format differs")) << check->GetDetail();
  std::filesystem::remove_all(dir);
}

}  // namespace
