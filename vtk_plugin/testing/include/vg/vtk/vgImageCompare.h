#pragma once
// Screenshots and their comparison with a reference image, with a tolerance that survives
// llvmpipe's small rasterisation differences: the mean absolute difference per channel, and
// the fraction of pixels where some channel differs by more than a threshold.
#include <filesystem>
#include <string>

#include <vtkSmartPointer.h>

class vtkImageData;
class vtkRenderWindow;

namespace vg::vtk {

struct ImageDifference {
  bool comparable{false};  // same size and channels
  std::string problem;     // why not comparable
  double mean_error{0};    // 0..255
  double bad_fraction{0};  // 0..1
};

inline constexpr int kBadPixelThreshold = 48;

vtkSmartPointer<vtkImageData> Capture(vtkRenderWindow* window);
// Throws std::runtime_error naming the file when it cannot be written.
void WritePng(vtkImageData* image, const std::filesystem::path& path);
// Throws std::runtime_error when the file is missing or not a PNG.
vtkSmartPointer<vtkImageData> ReadPng(const std::filesystem::path& path);
ImageDifference Compare(vtkImageData* actual, vtkImageData* reference);

}  // namespace vg::vtk
