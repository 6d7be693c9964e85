#include "Modules/Modeling/SelfLocator/SensorResetting.h"

#include "Libs/Math/Angle.h"
#include "Libs/Math/Random.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>
#include <vector>

namespace tessera
{
std::array<Pose2f, 2> posesFromGoal(const Eigen::Vector2f& left, const Eigen::Vector2f& right, const FieldModel& field)
{
  // The opponent goal's left post is field.posts[0], its right one field.posts[1].
  const Eigen::Vector2f& fieldLeft = field.posts[0].position;
  const Eigen::Vector2f& fieldRight = field.posts[1].position;
  const Eigen::Vector2f seen = right - left, known = fieldRight - fieldLeft;
  const float rotation = normalizeAngle(std::atan2(known.y(), known.x()) - std::atan2(seen.y(), seen.x()));
  const Eigen::Vector2f middleSeen = 0.5f * (left + right), middleKnown = 0.5f * (fieldLeft + fieldRight);
  const Pose2f pose(rotation, middleKnown - Eigen::Rotation2Df(rotation) * middleSeen);
  return {pose, pose.mirrored()};
}

Pose2f poseSeeingPost(const Eigen::Vector2f& post, float bearing, float distance, float direction)
{
  return Pose2f(normalizeAngle(direction - bearing),
                post - distance * Eigen::Vector2f(std::cos(direction), std::sin(direction)));
}

float drawOrientation(const OrientationBins* compass, std::mt19937& random)
{
  if(!compass)
    return uniform(random, -pi, pi);
  // A bin by its probability, then uniformly inside it.
  const OrientationBins& density = *compass;
  float u = uniform(random, 0.f, std::accumulate(density.begin(), density.end(), 0.f));
  int bin = 0;
  for(; bin < orientationBins - 1; ++bin)
  {
    u -= density[static_cast<std::size_t>(bin)];
    if(u <= 0.f)
      break;
  }
  return normalizeAngle(binOrientation(bin) + degToRad(uniform(random, -0.5f, 0.5f)));
}

Pose2f drawFromPercepts(const Observations& o, const FieldModel& field, const PerceptModelParameters& p,
                        const OrientationBins* compass, std::mt19937& random)
{
  auto noisyPost = [&](const Observations::Post& post)
  {
    const float bearing = post.bearing + gaussian(random, p.postBearingDeviation);
    const float distance = std::max(0.05f, post.distance * (1.f + gaussian(random, p.postDistanceDeviation)));
    return std::pair{bearing, distance};
  };
  if(o.goal)
  {
    const auto [lb, ld] = noisyPost(o.posts[static_cast<std::size_t>((*o.goal)[0])]);
    const auto [rb, rd] = noisyPost(o.posts[static_cast<std::size_t>((*o.goal)[1])]);
    return posesFromGoal(ld * Eigen::Vector2f(std::cos(lb), std::sin(lb)),
                         rd * Eigen::Vector2f(std::cos(rb), std::sin(rb)), field)[0];
  }
  if(!o.posts.empty())
  {
    const Observations::Post& post = o.posts[std::uniform_int_distribution<std::size_t>(0, o.posts.size() - 1)(random)];
    std::vector<const FieldPost*> candidates;
    for(const FieldPost& known : field.posts)
      if(post.side == PostSide::unknown || post.side == known.side)
        candidates.push_back(&known);
    for(int attempt = 0; attempt < 10; ++attempt)
    {
      const FieldPost& known =
          *candidates[std::uniform_int_distribution<std::size_t>(0, candidates.size() - 1)(random)];
      const auto [bearing, distance] = noisyPost(post);
      // The robot stands on the field side of the goal line.
      const float towardsGoal = known.opponentGoal ? 0.f : pi;
      const Pose2f pose =
          poseSeeingPost(known.position, bearing, distance, towardsGoal + uniform(random, -pi / 2.f, pi / 2.f));
      if(field.onCarpet(pose.translation))
        return pose;
    }
  }
  if(o.circle)
  {
    // The centre seen at c puts the robot at -R(theta) c for its orientation theta.
    const float sigma = p.circleDeviation + p.lineDeviationPerMetre * o.circleCentre.norm();
    const Eigen::Vector2f seen = o.circleCentre + Eigen::Vector2f(gaussian(random, sigma), gaussian(random, sigma));
    const float rotation = drawOrientation(compass, random);
    return Pose2f(rotation, -(Eigen::Rotation2Df(rotation) * seen));
  }
  return Pose2f(drawOrientation(compass, random), uniform(random, -field.carpetHalfLength, field.carpetHalfLength),
                uniform(random, -field.carpetHalfWidth, field.carpetHalfWidth));
}
} // namespace tessera
