#pragma once
/// @file
/// A point or vector in the vehicle axes of ISO 8855 (x forward, y left, z up), in metres for points. The
/// small value type of the suspension domain's public headers; the solvers use Eigen privately.

#include <cmath>

namespace chassis::suspension {

struct Vec3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};

inline constexpr Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline constexpr Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline constexpr Vec3 operator-(Vec3 a) { return {-a.x, -a.y, -a.z}; }
inline constexpr Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
inline constexpr Vec3 operator*(Vec3 a, double s) { return s * a; }
inline constexpr double Dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline constexpr Vec3 Cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double Norm(Vec3 a) { return std::sqrt(Dot(a, a)); }
/// a / |a|; the caller guarantees |a| > 0.
inline Vec3 Normalized(Vec3 a) { return (1.0 / Norm(a)) * a; }
/// The mirror image in the vehicle's centre plane (y -> -y): a left-hand hardpoint to its right-hand twin.
inline constexpr Vec3 MirrorY(Vec3 a) { return {a.x, -a.y, a.z}; }
inline bool IsFinite(Vec3 a) { return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z); }

}  // namespace chassis::suspension
