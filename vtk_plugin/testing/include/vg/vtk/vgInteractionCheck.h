#pragma once
// Checks of a scene after an interaction (vgInteractionPlayer), each answering pass or fail
// with a sentence saying what was found (GetDetail), for the application's own tests:
//
//   vtkNew<vgInteractionCheck> check;
//   EXPECT_TRUE(check->PropAt(cube, 0.1, 0, 0, 0.002)) << check->GetDetail();
//   EXPECT_TRUE(check->Screenshot(window, "reference/grab.png")) << check->GetDetail();
//
// (vg/vtk/vgInteractionGTest.h turns a check into a GoogleTest assertion with its detail.)
#include <string>

#include <vtkObject.h>

class vtkProp3D;
class vtkRenderWindow;

class vgInteractionCheck : public vtkObject {
 public:
  static vgInteractionCheck* New();
  vtkTypeMacro(vgInteractionCheck, vtkObject)
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // The prop's origin in world coordinates (its whole matrix: Position, Orientation,
  // UserMatrix / UserTransform) within toleranceM of (x, y, z).
  bool PropAt(vtkProp3D* prop, double x, double y, double z, double toleranceM);
  // The prop's rotation within toleranceDeg of Rx(rx) Ry(ry) Rz(rz) (degrees, the order of
  // the tracker's euler_deg), scale removed.
  bool PropRotation(vtkProp3D* prop, double rx, double ry, double rz, double toleranceDeg);
  // The window's image against a reference PNG: the mean absolute difference per channel
  // (0..255) at most maxMeanError and the fraction of pixels with a channel off by more than
  // 48 at most maxBadFraction (tolerates llvmpipe's rasterisation differences). A failing image
  // is written to ActualImageDirectory (when set) beside the reference's name.
  bool Screenshot(vtkRenderWindow* window, const char* referencePng, double maxMeanError = 3.0,
                  double maxBadFraction = 0.01);
  // Screenshot writes the reference instead of comparing (to make or renew references).
  void SetUpdateReferences(bool update) { this->UpdateReferences = update; }
  bool GetUpdateReferences() const { return this->UpdateReferences; }
  void SetActualImageDirectory(const char* directory) {
    this->ActualDirectory = directory ? directory : "";
  }
  const char* GetActualImageDirectory() const { return this->ActualDirectory.c_str(); }

  // What the last check found, passed or not.
  const char* GetDetail() const { return this->Detail.c_str(); }

 protected:
  vgInteractionCheck() = default;
  ~vgInteractionCheck() override = default;

 private:
  vgInteractionCheck(const vgInteractionCheck&) = delete;
  void operator=(const vgInteractionCheck&) = delete;
  bool Result(bool passed, std::string detail);
  bool UpdateReferences{false};
  std::string ActualDirectory;
  std::string Detail;
};
