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

// An OBJ file before VTK's OBJ reader sees it: every texture coordinate and normal a face, line
// or point refers to ("f v/vt/vn ...") is defined before it (1 is the first, -1 the last so far).
// VTK's reader dereferences them unchecked; vertex ids are CheckPolyData's. Throws SceneError
// "file: line N: ...".
void CheckObjFile(const std::filesystem::path& path);

// An STL file before VTK's STL reader sees it: unless it reads as ASCII STL (it begins with
// "solid" and its first 256 bytes are text), it is binary, and the triangle count of its header
// must be within the cell limit and fit the file's size (VTK allocates for the count it claims).
// Throws SceneError "file: ...".
void CheckStlFile(const std::filesystem::path& path);

// A mesh as read: point and cell counts within the limits, finite coordinates within bounds,
// cell arrays consistent and every point id within the point count. Throws SceneError
// "file: ..." naming the first bad cell.
void CheckPolyData(vtkPolyData* mesh, const std::string& file);

}  // namespace vg::vtk
