#pragma once
// Small angle helpers shared by the world model (radians unless the name says Deg).

#include <cmath>

namespace roost::world {

inline constexpr double kPi = 3.14159265358979323846;
constexpr double degToRad(double deg) {
  return deg * kPi / 180.0;
}
constexpr double radToDeg(double rad) {
  return rad * 180.0 / kPi;
}

// Wraps an angle into (-pi, pi].
inline double normalizeAngle(double a) {
  if (a <= kPi && a > -kPi) return a;  // the usual case, without the cost of remainder()
  a = std::remainder(a, 2.0 * kPi);
  return a <= -kPi ? a + 2.0 * kPi : a;
}

}  // namespace roost::world
