// One sample of the SelfLocator's particle filter: a pose hypothesis and its weight.
#pragma once

#include "Libs/Math/Pose2f.h"

#include <Eigen/Core>

namespace tessera
{
struct Particle
{
  Pose2f pose;
  float weight = 1.f;
  // (cos, sin) of the rotation, while estimating (set by ParticleClusters::estimate())
  Eigen::Vector2f heading = Eigen::Vector2f::UnitX();
};
} // namespace tessera
