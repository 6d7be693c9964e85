// Goal posts seen in this frame, in the robot frame. Both goals look alike (since 2012),
// so a post says nothing of which goal it belongs to; left/right is known only when the
// crossbar shows which side of the goal the post is on.
#pragma once

#include "Framework/Representation.h"

#include <Eigen/Core>
#include <vector>

namespace tessera
{
enum class PostSide
{
  unknown,
  left, // the left post of its goal, seen from the field
  right
};
TESSERA_ENUM(PostSide, {PostSide::unknown, "unknown"}, {PostSide::left, "left"}, {PostSide::right, "right"})

struct GoalPost
{
  Eigen::Vector2f position = Eigen::Vector2f::Zero();        // foot point on the ground, robot frame (m)
  Eigen::Vector2f positionInImage = Eigen::Vector2f::Zero(); // foot point (pixels)
  float bearing = 0.f;                                       // rad, left positive
  float distance = 0.f;                                      // m, on the ground
  PostSide side = PostSide::unknown;
};
TESSERA_SERIALIZE(GoalPost, position, positionInImage, bearing, distance, side)

struct GoalPercept
{
  std::vector<GoalPost> posts;
  double timestamp = 0.0;
};
TESSERA_REPRESENTATION(GoalPercept, posts, timestamp)
} // namespace tessera
