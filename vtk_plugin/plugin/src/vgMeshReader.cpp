#include "vgMeshReader.h"

#include <string>

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkExecutive.h>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkPLYReader.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>
#include <vtkXMLPolyDataReader.h>

#include "vg/scene/limits.hpp"
#include "vg/vtk/vgSceneView.h"
#include "vgMeshCheck.h"

namespace vg::vtk {

namespace {

// Adds one VTK message without its "ERROR: In file, line N" line and its "vtkClass (0x...): "
// prefix, which name VTK's source rather than the mesh.
void Append(std::string& messages, const char* call) {
  std::string text = call ? call : "error";
  if (text.rfind("ERROR: In ", 0) == 0 || text.rfind("Warning: In ", 0) == 0) {
    const auto newline = text.find('\n');
    text = newline == std::string::npos ? text : text.substr(newline + 1);
  }
  if (const auto colon = text.find("): ");
      text.rfind("vtk", 0) == 0 && colon != std::string::npos) {
    text = text.substr(colon + 3);
  }
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  if (text.empty()) return;
  if (!messages.empty()) messages += "; ";
  messages += text;
}

// What VTK would print through its output window (warnings and errors of objects without an
// error observer, the PLY library's generic warnings) while a mesh is read.
class vgCapturingOutputWindow : public vtkOutputWindow {
 public:
  static vgCapturingOutputWindow* New();
  vtkTypeMacro(vgCapturingOutputWindow, vtkOutputWindow)
  void DisplayText(const char* text) override { Append(this->Messages, text); }
  std::string Messages;

 protected:
  vgCapturingOutputWindow() = default;
  ~vgCapturingOutputWindow() override = default;
};
vtkStandardNewMacro(vgCapturingOutputWindow)

// Installs the capturing window and mutes vtkLogger's stderr copy of the same messages for
// its lifetime; restores both after (vtkLogger has no getter for the stderr level alone: the
// current cutoff is what an application that only logs to stderr has set).
class OutputCapture {
 public:
  OutputCapture()
      : previous_(vtkOutputWindow::GetInstance()),
        verbosity_(vtkLogger::GetCurrentVerbosityCutoff()) {
    vtkOutputWindow::SetInstance(window_);
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  }
  ~OutputCapture() {
    vtkOutputWindow::SetInstance(previous_);
    vtkLogger::SetStderrVerbosity(verbosity_);
  }
  OutputCapture(const OutputCapture&) = delete;
  OutputCapture& operator=(const OutputCapture&) = delete;
  const std::string& Messages() const { return window_->Messages; }

 private:
  vtkSmartPointer<vtkOutputWindow> previous_;
  vtkLogger::Verbosity verbosity_;
  vtkNew<vgCapturingOutputWindow> window_;
};

// Collects the readers' error messages instead of letting VTK print them.
struct ErrorCollector {
  std::string messages;
  static void OnError(vtkObject*, unsigned long, void* client, void* call) {
    Append(static_cast<ErrorCollector*>(client)->messages, static_cast<const char*>(call));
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
  if (std::filesystem::file_size(path) > vg::scene::limits::kMeshFileBytes) {
    throw SceneError(path.string() + ": mesh file is larger than " +
                     std::to_string(vg::scene::limits::kMeshFileBytes >> 20) + " MiB");
  }
  if (ext == ".ply") CheckPlyFile(path);  // VTK's PLY reader crashes on a file that lies
  if (ext == ".stl") CheckStlFile(path);
  if (ext == ".obj")
    CheckObjFile(path);  // and its OBJ reader follows texture/normal indices  // VTK's STL reader
                         // allocates what the count claims
  ErrorCollector errors;
  vtkNew<vtkCallbackCommand> onError;
  onError->SetCallback(&ErrorCollector::OnError);
  onError->SetClientData(&errors);
  reader->AddObserver(vtkCommand::ErrorEvent, onError);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, onError);
  {
    const OutputCapture capture;
    reader->Update();
    if (!capture.Messages().empty()) {
      if (!errors.messages.empty()) errors.messages += "; ";
      errors.messages += capture.Messages();
    }
  }
  vtkSmartPointer<vtkPolyData> mesh = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!errors.messages.empty()) {
    throw SceneError(path.string() + ": mesh file does not parse: " + errors.messages);
  }
  if (mesh == nullptr || mesh->GetNumberOfPoints() == 0 || mesh->GetNumberOfCells() == 0) {
    throw SceneError(path.string() + ": mesh file does not parse: no geometry read");
  }
  CheckPolyData(mesh, path.string());
  return mesh;
}

}  // namespace vg::vtk
