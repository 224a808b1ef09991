#include "vg/vtk/vgTrackerMath.h"

#include <algorithm>
#include <cmath>

#include <vtkMath.h>
#include <vtkMatrix4x4.h>

namespace vg::vtk {

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;

void Multiply(const double a[3][3], const double b[3][3], double out[3][3]) {
  double t[3][3];
  vtkMath::Multiply3x3(a, b, t);
  std::copy(&t[0][0], &t[0][0] + 9, &out[0][0]);
}
}  // namespace

void RotationFromEulerXYZ(const Vec3& deg, double r[3][3]) {
  const double cx = std::cos(deg[0] * kDeg), sx = std::sin(deg[0] * kDeg);
  const double cy = std::cos(deg[1] * kDeg), sy = std::sin(deg[1] * kDeg);
  const double cz = std::cos(deg[2] * kDeg), sz = std::sin(deg[2] * kDeg);
  const double rx[3][3] = {{1, 0, 0}, {0, cx, -sx}, {0, sx, cx}};
  const double ry[3][3] = {{cy, 0, sy}, {0, 1, 0}, {-sy, 0, cy}};
  const double rz[3][3] = {{cz, -sz, 0}, {sz, cz, 0}, {0, 0, 1}};
  double rxy[3][3];
  Multiply(rx, ry, rxy);
  Multiply(rxy, rz, r);
}

Vec3 EulerXYZFromRotation(const double r[3][3]) {
  // R = Rx Ry Rz: r02 = sin(ry), r12 = -sin(rx) cos(ry), r22 = cos(rx) cos(ry),
  // r01 = -cos(ry) sin(rz), r00 = cos(ry) cos(rz).
  const double ry = std::asin(std::clamp(r[0][2], -1.0, 1.0));
  double rx = 0;
  double rz = 0;
  if (std::abs(r[0][2]) < 1.0 - 1e-9) {
    rx = std::atan2(-r[1][2], r[2][2]);
    rz = std::atan2(-r[0][1], r[0][0]);
  } else {  // gimbal lock: put everything in rz
    rz = std::atan2(r[1][0], r[1][1]);
  }
  return {rx / kDeg, ry / kDeg, rz / kDeg};
}

void PlacementMatrix(const scene::Placement& p, vtkMatrix4x4* out) {
  double r[3][3];
  RotationFromEulerXYZ(p.rotation_deg, r);
  out->Identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out->SetElement(i, j, p.scale * r[i][j]);
    out->SetElement(i, 3, p.position_m[i]);
  }
}

Vec3 PointToWorld(const scene::TrackerToWorld& t2w, const Vec3& p) {
  double r[3][3];
  RotationFromEulerXYZ(t2w.rotation_deg, r);
  Vec3 out{};
  for (int i = 0; i < 3; ++i) {
    out[i] = t2w.scale * (r[i][0] * p[0] + r[i][1] * p[1] + r[i][2] * p[2]) + t2w.translation_m[i];
  }
  return out;
}

Vec3 DirectionToWorld(const scene::TrackerToWorld& t2w, const Vec3& d) {
  double r[3][3];
  RotationFromEulerXYZ(t2w.rotation_deg, r);
  Vec3 out{};
  for (int i = 0; i < 3; ++i) out[i] = r[i][0] * d[0] + r[i][1] * d[1] + r[i][2] * d[2];
  return out;
}

void DeviceToWorld(const scene::TrackerToWorld& t2w, const std::array<double, 3>& position_cam,
                   const std::array<double, 4>& q, vtkMatrix4x4* out) {
  double rt[3][3];
  RotationFromEulerXYZ(t2w.rotation_deg, rt);
  const double quat[4] = {q[0], q[1], q[2], q[3]};
  double rd[3][3];
  vtkMath::QuaternionToMatrix3x3(quat, rd);
  double rw[3][3];
  Multiply(rt, rd, rw);
  const Vec3 pw = PointToWorld(t2w, position_cam);
  out->Identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out->SetElement(i, j, rw[i][j]);
    out->SetElement(i, 3, pw[i]);
  }
}

void PhysicalToWorldMatrix(const scene::TrackerToWorld& t2w, vtkMatrix4x4* out) {
  double r[3][3];
  RotationFromEulerXYZ(t2w.rotation_deg, r);
  out->Identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out->SetElement(i, j, t2w.scale * r[i][j]);
    out->SetElement(i, 3, t2w.translation_m[i]);
  }
}

Vec3 TranslationOf(const vtkMatrix4x4* m) {
  return {m->GetElement(0, 3), m->GetElement(1, 3), m->GetElement(2, 3)};
}

void RotationOf(const vtkMatrix4x4* m, double r[3][3]) {
  for (int j = 0; j < 3; ++j) {
    const double n = std::sqrt(m->GetElement(0, j) * m->GetElement(0, j) +
                               m->GetElement(1, j) * m->GetElement(1, j) +
                               m->GetElement(2, j) * m->GetElement(2, j));
    for (int i = 0; i < 3; ++i) r[i][j] = n > 0 ? m->GetElement(i, j) / n : (i == j ? 1 : 0);
  }
}

double AngleBetweenDeg(const double a[3][3], const double b[3][3]) {
  // trace(A^T B) = 1 + 2 cos(angle)
  double trace = 0;
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) trace += a[k][i] * b[k][i];
  }
  return std::acos(std::clamp((trace - 1.0) / 2.0, -1.0, 1.0)) / kDeg;
}

}  // namespace vg::vtk
