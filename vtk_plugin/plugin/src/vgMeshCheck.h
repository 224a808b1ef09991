#pragma once
// Checks of mesh files and meshes that VTK's readers and mappers do not make: they trust point
// ids, element counts and file lengths, and crash or hang on a file that lies about them.
// Limits: vg/scene/limits.hpp (docs/reliability.md gives the reasons).
#include <filesystem>
#include <string>

class vtkPolyData;

namespace vg::vtk {

// A PLY file's header and body, before VTK's PLY reader sees it: the header parses, its counts
// are within the limits and fit the file's size, every element is there (ASCII: one line each,
// as VTK's reader reads them), list lengths are bounded and face indices name existing
// vertices. Throws SceneError "file: line N: ..." (ASCII, header) or "file: byte N: ..."
// (binary body).
void CheckPlyFile(const std::filesystem::path& path);

// A mesh as read: point and cell counts within the limits, finite coordinates within bounds,
// cell arrays consistent and every point id within the point count. Throws SceneError
// "file: ..." naming the first bad cell.
void CheckPolyData(vtkPolyData* mesh, const std::string& file);

}  // namespace vg::vtk
