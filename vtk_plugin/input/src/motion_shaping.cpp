#include "vg/input/motion_shaping.hpp"

#include <cmath>

namespace vg::input {

double length(const Vec3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

namespace {
Vec3 scaled(const Vec3& v, double k) { return {v[0] * k, v[1] * k, v[2] * k}; }
}  // namespace

Vec3 apply_dead_zone(const Vec3& offset, double dead_zone) {
  const double n = length(offset);
  if (n <= dead_zone || n == 0.0) return {0, 0, 0};
  return scaled(offset, (n - dead_zone) / n);
}

Vec3 fly_velocity(const Vec3& offset, double dead_zone, double gain, double max_speed) {
  const Vec3 v = scaled(apply_dead_zone(offset, dead_zone), gain);
  const double n = length(v);
  return n > max_speed ? scaled(v, max_speed / n) : v;
}

Vec3 limit_step(const Vec3& step, double max_speed, double dt) {
  const double limit = max_speed * (dt > 0 ? dt : 0);
  const double n = length(step);
  return n > limit && n > 0 ? scaled(step, limit / n) : step;
}

}  // namespace vg::input
