// The perceptors on frames rendered from Scenes/Lab2012.json (issue 6, part B), judged by
// the simulator's ground truth: the robot's true pose and the posts, lines and ball where
// FieldDimensions and the world put them. Poses are fixed or drawn from a seeded
// generator, so every run sees the same frames.
#include "PerceptionRig.h"

#include "Representations/Infrastructure/GroundTruthBall.h"
#include "Representations/Perception/BallPercept.h"
#include "Representations/Perception/FieldBoundary.h"
#include "Representations/Perception/GoalPercept.h"
#include "Representations/Perception/LinePercept.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

namespace tessera
{
using namespace perception;

namespace
{
/** A pose on the carpet away from the posts, the goals' insides and the scene's other robots. */
Pose2f randomPose(std::mt19937& random, const Rig& rig)
{
  std::uniform_real_distribution<float> x(-3.4f, 3.4f), y(-2.4f, 2.4f), rotation(-pi, pi);
  for(;;)
  {
    const Pose2f pose(rotation(random), x(random), y(random));
    const Eigen::Vector2f& p = pose.translation;
    bool free = !(std::abs(p.x()) > 2.85f && std::abs(p.y()) < 0.95f);
    for(const Eigen::Vector2f& post : truePosts(rig.field()))
      free = free && (p - post).norm() > 0.3f;
    for(std::size_t i = 0; i < rig.world.robots().size(); ++i)
      free = free && (static_cast<int>(i) == rig.index || (p - rig.world.robots()[i].pose.translation).norm() > 0.4f);
    if(free)
      return pose;
  }
}

/** Would the post's foot and a stretch above it be inside the image? */
bool postInView(const Rig& rig, const Eigen::Vector2f& post)
{
  const FieldDimensions& f = rig.field();
  const Eigen::Vector3f axis = fieldToRobot({post.x(), post.y(), 0.f}, rig.truePose());
  const Eigen::Vector2f front = axis.head<2>() - f.goalPostRadius * axis.head<2>().normalized();
  const auto foot = robotToImage({front.x(), front.y(), 0.f}, rig.get<CameraMatrix>(), rig.get<CameraInfo>());
  const CameraInfo& info = rig.get<CameraInfo>();
  return foot && foot->x() >= 10.f && foot->x() <= static_cast<float>(info.width) - 10.f && foot->y() >= 20.f &&
         foot->y() <= static_cast<float>(info.height) - 4.f;
}

/** The true post a percept is, if it is one: within 15% of its distance and 4 degrees of its bearing. */
int matchPost(const Rig& rig, const GoalPost& seen)
{
  const auto posts = truePosts(rig.field());
  for(std::size_t i = 0; i < posts.size(); ++i)
  {
    const Eigen::Vector3f p = fieldToRobot({posts[i].x(), posts[i].y(), 0.f}, rig.truePose());
    const float distance = p.head<2>().norm(), bearing = std::atan2(p.y(), p.x());
    if(std::abs(seen.distance - distance) < 0.15f * distance && angleDistance(seen.bearing, bearing) < degToRad(4.f))
      return static_cast<int>(i);
  }
  return -1;
}
} // namespace

TEST(PerceptionLab2012, GoalPostsWithinTenPercentAndTwoDegrees)
{
  Rig rig("Lab2012", true);
  int expected = 0, found = 0, labelled = 0, labelledRight = 0;
  float worstDistance = 0.f, worstBearing = 0.f;
  for(const float goal : {1.f, -1.f})
    for(const float distance : {1.5f, 2.5f, 3.5f, 4.5f, 5.5f})
      for(const float lateral : {-0.9f, 0.f, 0.9f})
      {
        const Eigen::Vector2f position(goal * (goalPostX(rig.field()) - distance), lateral);
        const Eigen::Vector2f toGoal = Eigen::Vector2f(goal * goalPostX(rig.field()), 0.f) - position;
        rig.look(Pose2f(std::atan2(toGoal.y(), toGoal.x()), position), 0.f, 0.05f);
        const GoalPercept& percept = rig.get<GoalPercept>();
        for(const Eigen::Vector2f& post : truePosts(rig.field()))
        {
          if(!postInView(rig, post))
            continue;
          ++expected;
          const Eigen::Vector3f p = fieldToRobot({post.x(), post.y(), 0.f}, rig.truePose());
          const float trueDistance = p.head<2>().norm(), trueBearing = std::atan2(p.y(), p.x());
          const GoalPost* nearest = nullptr;
          for(const GoalPost& seen : percept.posts)
            if(!nearest || angleDistance(seen.bearing, trueBearing) < angleDistance(nearest->bearing, trueBearing))
              nearest = &seen;
          ASSERT_NE(nearest, nullptr) << "no post seen from " << position.transpose() << ", post " << post.transpose();
          const float distanceError = std::abs(nearest->distance - trueDistance) / trueDistance;
          const float bearingError = radToDeg(angleDistance(nearest->bearing, trueBearing));
          EXPECT_LT(distanceError, 0.1f) << "from " << position.transpose() << ", post " << post.transpose();
          EXPECT_LT(bearingError, 2.f) << "from " << position.transpose() << ", post " << post.transpose();
          found += distanceError < 0.1f && bearingError < 2.f;
          worstDistance = std::max(worstDistance, distanceError);
          worstBearing = std::max(worstBearing, bearingError);
          if(nearest->side != PostSide::unknown)
          {
            ++labelled;
            labelledRight += (nearest->side == PostSide::left) == isLeftPost(post);
          }
        }
      }
  std::printf("[ posts    ] %d of %d posts in view found within 10%% / 2 deg; worst %.1f%%, %.2f deg; "
              "side given for %d, right for %d\n",
              found, expected, 100.f * worstDistance, worstBearing, labelled, labelledRight);
  EXPECT_GE(expected, 40);
  EXPECT_EQ(labelled, labelledRight);
  EXPECT_GE(labelled, expected / 2);
}

TEST(PerceptionLab2012, FewFalsePostsAndLinePointsOnTheLinesAtRandomPoses)
{
  Rig rig("Lab2012", false);
  std::mt19937 random(6);
  std::uniform_real_distribution<float> yaw(-1.f, 1.f), pitch(-0.1f, 0.35f);
  const int frames = 50;
  int falsePosts = 0, truePosts = 0, inView = 0, points = 0, pointsOnLines = 0, segments = 0, segmentsOnLines = 0;
  float worstPoint = 0.f;
  for(int frame = 0; frame < frames; ++frame)
  {
    const Pose2f pose = randomPose(random, rig);
    rig.look(pose, yaw(random), pitch(random));
    for(const Eigen::Vector2f& post : perception::truePosts(rig.field()))
      inView += postInView(rig, post);
    for(const GoalPost& seen : rig.get<GoalPercept>().posts)
    {
      const bool real = matchPost(rig, seen) >= 0;
      truePosts += real;
      falsePosts += !real;
      if(!real)
        std::printf("[ false    ] frame %d pose (%.2f, %.2f, %.2f): post at %.2f m, %.1f deg\n", frame,
                    pose.translation.x(), pose.translation.y(), pose.rotation, seen.distance, radToDeg(seen.bearing));
    }
    const LinePercept& lines = rig.get<LinePercept>();
    for(const Eigen::Vector2f& p : lines.points)
    {
      const float d = distanceToMarkings(rig.field(), toField(pose, p));
      ++points;
      pointsOnLines += d <= 0.1f;
      worstPoint = std::max(worstPoint, d);
    }
    for(const LineSegment& s : lines.segments)
    {
      ++segments;
      segmentsOnLines += distanceToMarkings(rig.field(), toField(pose, s.from)) <= 0.15f &&
                         distanceToMarkings(rig.field(), toField(pose, s.to)) <= 0.15f;
    }
  }
  std::printf("[ posts    ] %d frames: %d false posts (%.2f a frame), %d true ones (%d posts in view)\n", frames,
              falsePosts, static_cast<float>(falsePosts) / frames, truePosts, inView);
  std::printf("[ lines    ] %d points, %.1f%% within 10 cm of a marking (worst %.2f m); %d segments, %.1f%% with both "
              "ends within 15 cm\n",
              points, 100.f * pointsOnLines / std::max(points, 1), worstPoint, segments,
              100.f * segmentsOnLines / std::max(segments, 1));
  EXPECT_LE(falsePosts, frames / 25); // at most one false post in 25 frames
  EXPECT_GE(points, 20 * frames);
  EXPECT_GE(pointsOnLines, 0.95 * points);
  EXPECT_GE(segmentsOnLines, 0.9 * segments);
}

TEST(PerceptionLab2012, CentreCircleFoundWhereItIs)
{
  Rig rig("Lab2012", true);
  int frames = 0, seen = 0, right = 0;
  for(const float distance : {1.2f, 1.6f, 2.0f, 2.5f})
    for(const float angle : {0.f, 1.f, 2.f, 3.f, 4.f, 5.f})
    {
      // Looking at the centre from `distance` away, from direction `angle`.
      const Eigen::Vector2f position = distance * Eigen::Vector2f(std::cos(angle), std::sin(angle));
      rig.look(Pose2f(normalizeAngle(angle + pi), position), 0.f, 0.3f);
      ++frames;
      const LinePercept& lines = rig.get<LinePercept>();
      if(!lines.centreCircleSeen)
        continue;
      ++seen;
      right += toField(rig.truePose(), lines.centreCircle).norm() < 0.15f;
    }
  std::printf("[ circle   ] seen in %d of %d frames looking at it, %d times within 15 cm of the centre\n", seen, frames,
              right);
  EXPECT_EQ(right, seen);
  EXPECT_GE(seen, frames * 3 / 4);
}

TEST(PerceptionLab2012, BallWithinTenPercent)
{
  Rig rig("Lab2012", true);
  std::mt19937 random(7);
  std::uniform_real_distribution<float> distance(0.4f, 4.5f), bearing(-0.4f, 0.4f), heading(-pi, pi);
  std::uniform_real_distribution<float> x(-2.5f, 2.5f), y(-1.8f, 1.8f);
  int frames = 0, seen = 0, accurate = 0;
  float worst = 0.f;
  while(frames < 30)
  {
    const Pose2f pose(heading(random), x(random), y(random));
    const float d = distance(random), b = bearing(random);
    const Eigen::Vector2f ball = pose * Eigen::Vector2f(d * std::cos(b), d * std::sin(b));
    if(std::abs(ball.x()) > 3.3f || std::abs(ball.y()) > 2.3f)
      continue;
    rig.world.setBall(ball);
    rig.look(pose, b, d < 1.2f ? 0.45f : 0.1f);
    const Eigen::Vector2f truth = rig.get<GroundTruthBall>().relative;
    const auto pixel =
        robotToImage({truth.x(), truth.y(), rig.field().ballRadius}, rig.get<CameraMatrix>(), rig.get<CameraInfo>());
    if(!pixel || pixel->x() < 10.f || pixel->y() < 10.f || pixel->x() > 630.f || pixel->y() > 470.f)
      continue;
    ++frames;
    const BallPercept& percept = rig.get<BallPercept>();
    if(!percept.seen)
    {
      std::printf("[ ball     ] not seen at %.2f m, %.1f deg\n", truth.norm(),
                  radToDeg(std::atan2(truth.y(), truth.x())));
      continue;
    }
    ++seen;
    const float error = (percept.position - truth).norm() / truth.norm();
    accurate += error < 0.1f;
    worst = std::max(worst, error);
  }
  std::printf("[ ball     ] seen in %d of %d frames, %d within 10%% of its distance (worst %.1f%%)\n", seen, frames,
              accurate, 100.f * worst);
  EXPECT_EQ(seen, frames);
  EXPECT_EQ(accurate, seen);
}
} // namespace tessera
