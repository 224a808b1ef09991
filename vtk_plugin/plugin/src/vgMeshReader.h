#pragma once
// Reads a mesh file (STL, OBJ, VTP, PLY) with VTK's readers; errors become exceptions.
#include <filesystem>

#include <vtkSmartPointer.h>

class vtkPolyData;

namespace vg::vtk {

// Throws SceneError when the file has an unknown extension, cannot be parsed, or holds no
// points or cells.
vtkSmartPointer<vtkPolyData> ReadMesh(const std::filesystem::path& path);

}  // namespace vg::vtk
