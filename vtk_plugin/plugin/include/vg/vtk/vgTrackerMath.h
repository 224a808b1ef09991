#pragma once
// Poses between the tracker (camera frame, docs/design.md 4) and the VTK world, as 4x4 matrices.
#include <array>

#include "vg/scene/scene.hpp"

class vtkMatrix4x4;

namespace vg::vtk {

using Vec3 = std::array<double, 3>;

// R = Rx(rx) Ry(ry) Rz(rz), angles in degrees (docs/design.md 4), row-major 3x3.
void RotationFromEulerXYZ(const Vec3& deg, double r[3][3]);
// The inverse: Euler angles (degrees) of R = Rx Ry Rz.
Vec3 EulerXYZFromRotation(const double r[3][3]);

// [scale * R | position] of an object placement.
void PlacementMatrix(const scene::Placement& placement, vtkMatrix4x4* out);

// A device pose in the world: position p_w = s R_t p_cam + t, orientation R_t R_dev (rigid:
// the tracker-to-world scale applies to positions only).
void DeviceToWorld(const scene::TrackerToWorld& t2w, const std::array<double, 3>& position_cam,
                   const std::array<double, 4>& quaternion_wxyz, vtkMatrix4x4* out);
// The tracker-to-world transform as a matrix [scale * R | t] (the physical-to-world matrix).
void PhysicalToWorldMatrix(const scene::TrackerToWorld& t2w, vtkMatrix4x4* out);
Vec3 PointToWorld(const scene::TrackerToWorld& t2w, const Vec3& position_cam);
Vec3 DirectionToWorld(const scene::TrackerToWorld& t2w, const Vec3& direction_cam);

// Translation of a matrix, and its rotation with any uniform scale divided out.
Vec3 TranslationOf(const vtkMatrix4x4* m);
void RotationOf(const vtkMatrix4x4* m, double r[3][3]);
// Angle (degrees) of the rotation taking a to b.
double AngleBetweenDeg(const double a[3][3], const double b[3][3]);

}  // namespace vg::vtk
