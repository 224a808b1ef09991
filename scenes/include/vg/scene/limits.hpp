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

// Interaction block (a scene's "interaction" or an --interaction file): [low, high] of each
// number; docs/reliability.md gives the reasons.
struct Range {
  double low, high;
};
inline constexpr Range kDeadZoneM{0, 1};             // navigation.dead_zone_m
inline constexpr Range kNavigationGain{1e-3, 1000};  // navigation.gain
inline constexpr Range kMaxSpeedMps{1e-3, 1000};     // navigation.max_speed_mps
inline constexpr Range kRollGain{-100, 100};         // navigation.roll_gain
inline constexpr Range kDwellS{0, 60};               // laser.dwell_s (0: off)
inline constexpr Range kDwellRadiusPx{0.1, 10000};   // laser.dwell_radius_px
inline constexpr Range kLostAfterS{0.01, 3600};      // lost_after_s
inline constexpr Range kMaxPositionM{0.01, 100};     // max_position_m
inline constexpr Range kCursorMarginPx{1, 1e6};      // cursor_margin_px
inline constexpr Range kGrabRadiusM{0, 10};          // grab_radius_m
inline constexpr Range kEyeSeparationM{0, 0.2};      // stereo.eye_separation_m

// Meshes (STL, OBJ, PLY, VTP).
inline constexpr std::uintmax_t kMeshFileBytes = std::uintmax_t{256} << 20;
inline constexpr std::uintmax_t kSceneMeshBytes = std::uintmax_t{1} << 30;  // all objects' meshes
inline constexpr std::size_t kMeshPoints = 10'000'000;
inline constexpr std::size_t kMeshCells = 10'000'000;
inline constexpr std::size_t kCellPoints = 1024;  // points of one polygon, line or strip
inline constexpr double kMeshCoordinate = 1e6;    // |coordinate| of a mesh point (mesh units)

}  // namespace vg::scene::limits
