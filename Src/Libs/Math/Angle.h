// Angle helpers: the convention is radians normalized to (-pi, pi].
#pragma once

#include <cmath>
#include <numbers>

namespace tessera
{
constexpr float pi = std::numbers::pi_v<float>;

constexpr float degToRad(float degrees)
{
  return degrees * pi / 180.f;
}
constexpr float radToDeg(float radians)
{
  return radians * 180.f / pi;
}

/** Maps any angle to (-pi, pi]. */
inline float normalizeAngle(float angle)
{
  angle = std::remainder(angle, 2.f * pi); // [-pi, pi]
  return angle <= -pi ? angle + 2.f * pi : angle;
}

/** Smallest absolute difference between two angles, in [0, pi]. */
inline float angleDistance(float a, float b)
{
  return std::abs(normalizeAngle(a - b));
}
} // namespace tessera
