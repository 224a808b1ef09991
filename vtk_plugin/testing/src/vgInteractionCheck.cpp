#include "vg/vtk/vgInteractionCheck.h"

#include <cmath>
#include <filesystem>
#include <sstream>

#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkObjectFactory.h>
#include <vtkProp3D.h>
#include <vtkRenderWindow.h>

#include "vg/vtk/vgImageCompare.h"
#include "vg/vtk/vgTrackerMath.h"

vtkStandardNewMacro(vgInteractionCheck);

namespace {

std::string Fmt(const vg::vtk::Vec3& v) {
  std::ostringstream o;
  o.precision(4);
  o << "(" << v[0] << ", " << v[1] << ", " << v[2] << ")";
  return o.str();
}

}  // namespace

bool vgInteractionCheck::Result(bool passed, std::string detail) {
  this->Detail = std::move(detail);
  return passed;
}

bool vgInteractionCheck::PropAt(vtkProp3D* prop, double x, double y, double z, double toleranceM) {
  if (!prop) return this->Result(false, "PropAt: no prop");
  const auto p = vg::vtk::TranslationOf(prop->GetMatrix());
  const double d = std::hypot(p[0] - x, p[1] - y, p[2] - z);
  std::ostringstream o;
  o.precision(3);
  o << "at " << Fmt(p) << ", " << d * 1000 << " mm from " << Fmt({x, y, z}) << " (tolerance "
    << toleranceM * 1000 << " mm)";
  return this->Result(d <= toleranceM, o.str());
}

bool vgInteractionCheck::PropRotation(vtkProp3D* prop, double rx, double ry, double rz,
                                      double toleranceDeg) {
  if (!prop) return this->Result(false, "PropRotation: no prop");
  double actual[3][3], expected[3][3];
  vg::vtk::RotationOf(prop->GetMatrix(), actual);
  vg::vtk::RotationFromEulerXYZ({rx, ry, rz}, expected);
  const double angle = vg::vtk::AngleBetweenDeg(actual, expected);
  std::ostringstream o;
  o.precision(3);
  o << "rotation " << Fmt(vg::vtk::EulerXYZFromRotation(actual)) << " deg, " << angle
    << " deg from " << Fmt({rx, ry, rz}) << " (tolerance " << toleranceDeg << " deg)";
  return this->Result(angle <= toleranceDeg, o.str());
}

bool vgInteractionCheck::Screenshot(vtkRenderWindow* window, const char* referencePng,
                                    double maxMeanError, double maxBadFraction) {
  if (!window || !referencePng) return this->Result(false, "Screenshot: no window or reference");
  const std::filesystem::path reference(referencePng);
  try {
    const auto image = vg::vtk::Capture(window);
    if (this->UpdateReferences) {
      vg::vtk::WritePng(image, reference);
      return this->Result(true, "reference written: " + reference.string());
    }
    const auto diff = vg::vtk::Compare(image, vg::vtk::ReadPng(reference));
    if (!diff.comparable) return this->Result(false, diff.problem);
    std::ostringstream o;
    o.precision(3);
    o << "mean error " << diff.mean_error << " (max " << maxMeanError << "), "
      << diff.bad_fraction * 100 << "% pixels off by > " << vg::vtk::kBadPixelThreshold << " (max "
      << maxBadFraction * 100 << "%)";
    const bool passed = diff.mean_error <= maxMeanError && diff.bad_fraction <= maxBadFraction;
    if (!passed && !this->ActualDirectory.empty()) {
      const auto out = std::filesystem::path(this->ActualDirectory) / reference.filename();
      vg::vtk::WritePng(image, out);
      o << "; actual image written to " << out.string();
    }
    return this->Result(passed, o.str());
  } catch (const std::exception& e) {
    return this->Result(false, e.what());
  }
}

void vgInteractionCheck::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "UpdateReferences: " << this->UpdateReferences << "\n";
  os << indent << "ActualImageDirectory: " << this->ActualDirectory << "\n";
  os << indent << "Detail: " << this->Detail << "\n";
}
