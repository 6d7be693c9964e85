// The ball as seen in this frame: where it is in the image and on the field (robot frame).
#pragma once

#include "Framework/Representation.h"

#include <Eigen/Core>

namespace tessera
{
struct BallPercept
{
  bool seen = false;
  Eigen::Vector2f position = Eigen::Vector2f::Zero();        // on the ground, robot frame (m)
  Eigen::Vector2f positionInImage = Eigen::Vector2f::Zero(); // centre (pixels)
  float radiusInImage = 0.f;                                 // pixels
  double timestamp = 0.0;
};
TESSERA_REPRESENTATION(BallPercept, seen, position, positionInImage, radiusInImage, timestamp)
} // namespace tessera
