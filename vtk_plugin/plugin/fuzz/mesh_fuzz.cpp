// libFuzzer target for the mesh files a scene names: any bytes are a mesh file, read with
// ReadMesh (a PLY file through CheckPlyFile first, then VTK's reader, then CheckPolyData). Byte 0
// of the input picks the extension (.ply .obj .stl .vtp), the rest is the file. The contract:
// the mesh loads with points and cells within the limits, or it is refused with a SceneError
// naming the file. A crash, a sanitizer report, any other exception, a 10 s hang or 1 GB of
// memory is a finding (VTK's readers are not instrumented: coverage comes from the checks).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <iterator>
#include <string>

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include "vg/fuzzing/scratch_file.hpp"
#include "vg/scene/limits.hpp"
#include "vg/vtk/vgSceneView.h"
#include "vgMeshReader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const char* const kExtensions[] = {".ply", ".obj", ".stl", ".vtp"};
  if (size < 1) return 0;
  const std::string name = std::string("mesh") + kExtensions[data[0] % std::size(kExtensions)];
  const vg::fuzzing::ScratchFile scratch(name, data + 1, size - 1);
  const auto& path = scratch.path();
  try {
    const vtkSmartPointer<vtkPolyData> mesh = vg::vtk::ReadMesh(path);
    if (!mesh || mesh->GetNumberOfPoints() <= 0 || mesh->GetNumberOfCells() <= 0) std::abort();
  } catch (const vg::vtk::SceneError& e) {
    if (std::string(e.what()).find(path.string()) == std::string::npos) std::abort();
  }
  return 0;
}
