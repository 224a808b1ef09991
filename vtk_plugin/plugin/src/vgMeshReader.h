#pragma once
// Reads a mesh file (STL, OBJ, VTP, PLY) with VTK's readers; errors become exceptions.
#include <filesystem>

#include <vtkSmartPointer.h>

class vtkPolyData;

namespace vg::vtk {

// Throws SceneError when the file has an unknown extension, is larger than the limit, cannot
// be parsed (what VTK reports is the message, none of it printed), holds no points or cells,
// or fails the checks of vgMeshCheck.h (PLY before reading, every mesh after).
vtkSmartPointer<vtkPolyData> ReadMesh(const std::filesystem::path& path);

}  // namespace vg::vtk
