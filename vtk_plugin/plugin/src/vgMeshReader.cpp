#include "vgMeshReader.h"

#include <string>

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkExecutive.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>
#include <vtkXMLPolyDataReader.h>

#include "vg/vtk/vgSceneView.h"

namespace vg::vtk {

namespace {

// Collects the readers' error messages instead of letting VTK print them.
struct ErrorCollector {
  std::string messages;
  static void OnError(vtkObject*, unsigned long, void* client, void* call) {
    auto* self = static_cast<ErrorCollector*>(client);
    if (!self->messages.empty()) self->messages += "; ";
    std::string text = call ? static_cast<const char*>(call) : "error";
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    self->messages += text;
  }
};

template <class Reader>
vtkSmartPointer<vtkAlgorithm> Make(const std::filesystem::path& path) {
  auto reader = vtkSmartPointer<Reader>::New();
  reader->SetFileName(path.c_str());
  return reader;
}

}  // namespace

vtkSmartPointer<vtkPolyData> ReadMesh(const std::filesystem::path& path) {
  const std::string ext = path.extension().string();
  vtkSmartPointer<vtkAlgorithm> reader;
  if (ext == ".stl") {
    reader = Make<vtkSTLReader>(path);
  } else if (ext == ".obj") {
    reader = Make<vtkOBJReader>(path);
  } else if (ext == ".ply") {
    reader = Make<vtkPLYReader>(path);
  } else if (ext == ".vtp") {
    reader = Make<vtkXMLPolyDataReader>(path);
  } else {
    throw SceneError(path.string() + ": unsupported mesh format \"" + ext + "\"");
  }
  if (!std::filesystem::is_regular_file(path)) {
    throw SceneError(path.string() + ": mesh file does not exist");
  }
  ErrorCollector errors;
  vtkNew<vtkCallbackCommand> onError;
  onError->SetCallback(&ErrorCollector::OnError);
  onError->SetClientData(&errors);
  reader->AddObserver(vtkCommand::ErrorEvent, onError);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, onError);
  reader->Update();
  vtkSmartPointer<vtkPolyData> mesh = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!errors.messages.empty()) {
    throw SceneError(path.string() + ": mesh file does not parse: " + errors.messages);
  }
  if (mesh == nullptr || mesh->GetNumberOfPoints() == 0 || mesh->GetNumberOfCells() == 0) {
    throw SceneError(path.string() + ": mesh file does not parse: no geometry read");
  }
  return mesh;
}

}  // namespace vg::vtk
