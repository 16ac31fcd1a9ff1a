#pragma once
// A 3D vector value type, the twin of vec2.hpp.  Used for positions (m), velocities (m/s),
// forces (N) and torques (N m) of the sphere DEM.  The operations are written the same way
// as Vec2's, component by component, so that a law templated on the vector type does the
// same arithmetic in 2D and 3D.
#include <cmath>

namespace hgmf {

struct Vec3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;

  constexpr Vec3& operator+=(const Vec3 other) noexcept {
    x += other.x;
    y += other.y;
    z += other.z;
    return *this;
  }
  constexpr Vec3& operator-=(const Vec3 other) noexcept {
    x -= other.x;
    y -= other.y;
    z -= other.z;
    return *this;
  }
  constexpr Vec3& operator*=(const double s) noexcept {
    x *= s;
    y *= s;
    z *= s;
    return *this;
  }
  friend constexpr Vec3 operator+(Vec3 a, const Vec3 b) noexcept { return a += b; }
  friend constexpr Vec3 operator-(Vec3 a, const Vec3 b) noexcept { return a -= b; }
  friend constexpr Vec3 operator-(const Vec3 a) noexcept { return {-a.x, -a.y, -a.z}; }
  friend constexpr Vec3 operator*(Vec3 a, const double s) noexcept { return a *= s; }
  friend constexpr Vec3 operator*(const double s, Vec3 a) noexcept { return a *= s; }
  friend constexpr Vec3 operator/(const Vec3 a, const double s) noexcept {
    return {a.x / s, a.y / s, a.z / s};
  }
  friend constexpr bool operator==(const Vec3&, const Vec3&) noexcept = default;
};

[[nodiscard]] constexpr double dot(const Vec3 a, const Vec3 b) noexcept {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
[[nodiscard]] constexpr Vec3 cross(const Vec3 a, const Vec3 b) noexcept {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
[[nodiscard]] constexpr double norm2(const Vec3 a) noexcept { return dot(a, a); }
[[nodiscard]] inline double norm(const Vec3 a) noexcept { return std::sqrt(norm2(a)); }

}  // namespace hgmf
