#pragma once
// Shaping hand motion into camera motion for navigation: a dead zone around the neutral hand
// position, a gain, and a speed limit. Pure functions, units metres and seconds.
#include <array>

namespace vg::input {

using Vec3 = std::array<double, 3>;

// Offset with the dead zone taken out radially: zero inside it, continuous at its edge.
Vec3 apply_dead_zone(const Vec3& offset, double dead_zone);

// Fly velocity (world m/s) from a hand offset (world m): gain * dead-zoned offset, with its
// length clamped to max_speed.
Vec3 fly_velocity(const Vec3& offset, double dead_zone, double gain, double max_speed);

// A displacement clamped so that it does not exceed max_speed * dt.
Vec3 limit_step(const Vec3& step, double max_speed, double dt);

double length(const Vec3& v);

}  // namespace vg::input
