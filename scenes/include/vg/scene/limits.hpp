#pragma once
// The bounds the scene, mesh and scenario readers enforce; docs/reliability.md gives the reason
// for each. Input beyond a bound is refused with a located error, never clamped.
#include <cstddef>
#include <cstdint>

namespace vg::scene::limits {

// Any JSON input file (scene, interaction, scenario).
inline constexpr std::uintmax_t kJsonFileBytes = std::uintmax_t{16} << 20;

// Scenes.
inline constexpr std::size_t kObjects = 1000;
inline constexpr std::size_t kLights = 16;
inline constexpr std::size_t kNameBytes = 128;  // object names
inline constexpr std::size_t kLabelChars = 64;  // UTF-8 code points of an object's label
inline constexpr double kCoordinateM = 1000.0;  // |x|, |y|, |z| of every position in metres
inline constexpr double kMinLengthM = 1e-6;     // sizes, radii, heights
inline constexpr double kMaxLengthM = 1000.0;
inline constexpr double kMinScale = 1e-6;
inline constexpr double kMaxScale = 1e6;
inline constexpr double kRotationDeg = 360.0;  // |angle| of each Euler angle

// Meshes (STL, OBJ, PLY, VTP).
inline constexpr std::uintmax_t kMeshFileBytes = std::uintmax_t{256} << 20;
inline constexpr std::uintmax_t kSceneMeshBytes = std::uintmax_t{1} << 30;  // all objects' meshes
inline constexpr std::size_t kMeshPoints = 10'000'000;
inline constexpr std::size_t kMeshCells = 10'000'000;
inline constexpr std::size_t kCellPoints = 1024;  // points of one polygon, line or strip
inline constexpr double kMeshCoordinate = 1e6;    // |coordinate| of a mesh point (mesh units)

}  // namespace vg::scene::limits
