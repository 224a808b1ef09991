#include "vg/vtk/vgImageCompare.h"

#include <cstdlib>
#include <stdexcept>

#include <vtkErrorCode.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkWindowToImageFilter.h>

namespace vg::vtk {

vtkSmartPointer<vtkImageData> Capture(vtkRenderWindow* window) {
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  return image;
}

void WritePng(vtkImageData* image, const std::filesystem::path& path) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(image);
  writer->Write();
  if (writer->GetErrorCode() != vtkErrorCode::NoError)
    throw std::runtime_error("cannot write " + path.string() + ": " +
                             vtkErrorCode::GetStringFromErrorCode(writer->GetErrorCode()));
}

vtkSmartPointer<vtkImageData> ReadPng(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path)) {
    throw std::runtime_error("reference image does not exist: " + path.string());
  }
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile(path.c_str())) {
    throw std::runtime_error("reference image is not a PNG: " + path.string());
  }
  reader->SetFileName(path.c_str());
  reader->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(reader->GetOutput());
  return image;
}

ImageDifference Compare(vtkImageData* actual, vtkImageData* reference) {
  ImageDifference d;
  int a[3], r[3];
  actual->GetDimensions(a);
  reference->GetDimensions(r);
  const int channels = actual->GetNumberOfScalarComponents();
  if (a[0] != r[0] || a[1] != r[1] || channels != reference->GetNumberOfScalarComponents() ||
      actual->GetScalarType() != VTK_UNSIGNED_CHAR ||
      reference->GetScalarType() != VTK_UNSIGNED_CHAR) {
    d.problem = "size or format differs: " + std::to_string(a[0]) + "x" + std::to_string(a[1]) +
                " vs reference " + std::to_string(r[0]) + "x" + std::to_string(r[1]);
    return d;
  }
  const auto* pa = static_cast<const unsigned char*>(actual->GetScalarPointer());
  const auto* pr = static_cast<const unsigned char*>(reference->GetScalarPointer());
  const long pixels = static_cast<long>(a[0]) * a[1];
  double sum = 0;
  long bad = 0;
  for (long i = 0; i < pixels; ++i) {
    bool isBad = false;
    for (int c = 0; c < channels; ++c) {
      const int diff = std::abs(int(pa[i * channels + c]) - int(pr[i * channels + c]));
      sum += diff;
      isBad = isBad || diff > kBadPixelThreshold;
    }
    bad += isBad;
  }
  d.comparable = true;
  d.mean_error = sum / static_cast<double>(pixels * channels);
  d.bad_fraction = static_cast<double>(bad) / static_cast<double>(pixels);
  return d;
}

}  // namespace vg::vtk
