// Field line observations of this frame in the robot frame: points on the lines' centres,
// the segments they form, and the centre circle when it was recognized.
#pragma once

#include "Framework/Representation.h"

#include <Eigen/Core>
#include <vector>

namespace tessera
{
struct LineSegment
{
  Eigen::Vector2f from = Eigen::Vector2f::Zero(); // robot frame (m)
  Eigen::Vector2f to = Eigen::Vector2f::Zero();
};
TESSERA_SERIALIZE(LineSegment, from, to)

struct LinePercept
{
  std::vector<Eigen::Vector2f> points; // on line centres, robot frame (m)
  std::vector<LineSegment> segments;
  bool centreCircleSeen = false;
  Eigen::Vector2f centreCircle = Eigen::Vector2f::Zero(); // its centre, robot frame
  double timestamp = 0.0;
};
TESSERA_REPRESENTATION(LinePercept, points, segments, centreCircleSeen, centreCircle, timestamp)
} // namespace tessera
