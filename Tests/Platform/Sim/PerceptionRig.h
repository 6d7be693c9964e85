// For the perception tests on rendered frames: the perception rig in a scene with image
// noise but without errors in the camera matrix, and the ground truth the percepts are
// judged by, worked out from FieldDimensions alone: where the posts stand and how far a
// field point is from the nearest field marking.
#pragma once

#include "Evaluation/PerceptionRig.h"
#include "Representations/Configuration/FieldDimensions.h"
#include "Representations/Infrastructure/GroundTruthRobotPose.h"
#include "Simulator/Scene.h"
#include "Tools/Geometry/Projection.h"

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace tessera::perception
{
/** A scene with robot 1:1 (team 1: its field frame is the global frame) running the perception. */
struct Rig : PerceptionRig
{
  /** `alone`: the other robots leave the scene, so that nothing hides what a test expects to be seen. */
  Rig(const std::string& sceneName, bool alone, const std::string& location = "Default")
      : PerceptionRig(load(sceneName, alone),
                      Config::fromRoot(TESSERA_SOURCE_DIR "/Config", {"Default", location, "Default"}))
  {
  }

  static Scene load(const std::string& name, bool alone)
  {
    Scene s = loadScene(TESSERA_SOURCE_DIR "/Scenes/" + name + ".json");
    // The perceptors are judged against the true geometry, so their camera matrix must be the
    // true one: no camera mount, inertial or head joint errors (these move what is seen by
    // about 30 cm at 3 m for a degree of tilt). The image noise stays: coping with it is their job.
    s.noise.cameraMount = {0.f, 0.f, 0.f};
    s.noise.inertial = {0.f, 0.f, 0.f};
    s.noise.headJoints = 0.f;
    if(alone)
    {
      std::erase_if(s.robots, [](const SceneRobot& r) { return r.team != 1 || r.number != 1; });
      s.ball = {100.f, 100.f}; // out of sight
    }
    return s;
  }

  const FieldDimensions& field() const { return get<FieldDimensions>(); }
  Pose2f truePose() const { return get<GroundTruthRobotPose>().pose; }
};

/** The four posts' centres on the ground, field frame. */
inline std::array<Eigen::Vector2f, 4> truePosts(const FieldDimensions& f)
{
  const float x = goalPostX(f), y = f.goalPostY();
  return {Eigen::Vector2f(x, y), Eigen::Vector2f(x, -y), Eigen::Vector2f(-x, y), Eigen::Vector2f(-x, -y)};
}

/** Seen from the field, the left post of its goal: +y at the +x goal, -y at the -x goal. */
inline bool isLeftPost(const Eigen::Vector2f& post)
{
  return post.x() * post.y() > 0.f;
}

inline float distanceToSegment(const Eigen::Vector2f& p, const Eigen::Vector2f& a, const Eigen::Vector2f& b)
{
  const Eigen::Vector2f ab = b - a;
  const float t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.f, 1.f);
  return (p - (a + t * ab)).norm();
}

/**
 * Distance (m) from a field point to the nearest marking's centre: the lines as the rules
 * lay them out (field length and width to the lines' outer edges, the penalty area's lines
 * inside it), the centre circle, the penalty marks and the centre mark.
 */
inline float distanceToMarkings(const FieldDimensions& f, const Eigen::Vector2f& p)
{
  const float l = f.halfLength(), w = f.halfWidth(), h = 0.5f * f.lineWidth;
  std::vector<std::pair<Eigen::Vector2f, Eigen::Vector2f>> lines = {
      {{-l, w - h}, {l, w - h}}, {{-l, -w + h}, {l, -w + h}}, {{-l + h, -w}, {-l + h, w}},
      {{l - h, -w}, {l - h, w}}, {{0.f, -w}, {0.f, w}},       {{-0.05f, 0.f}, {0.05f, 0.f}}};
  for(const float side : {-1.f, 1.f})
  {
    for(const auto& [length, width] :
        {std::pair{f.penaltyAreaLength, f.penaltyAreaWidth}, {f.goalAreaLength, f.goalAreaWidth}})
    {
      if(length <= 0.f || width <= 0.f)
        continue;
      const float front = side * (l - length + h), goal = side * l, y = 0.5f * width - h;
      lines.push_back({{front, -y - h}, {front, y + h}});
      lines.push_back({{front, y}, {goal, y}});
      lines.push_back({{front, -y}, {goal, -y}});
    }
    const float mark = side * (l - f.penaltyMarkDistance);
    lines.push_back({{mark - 0.05f, 0.f}, {mark + 0.05f, 0.f}});
    lines.push_back({{mark, -0.05f}, {mark, 0.05f}});
  }
  float best = std::abs(p.norm() - f.centreCircleRadius);
  for(const auto& [a, b] : lines)
    best = std::min(best, distanceToSegment(p, a, b));
  return best;
}

/** Robot frame -> field frame. */
inline Eigen::Vector2f toField(const Pose2f& robotPose, const Eigen::Vector2f& relative)
{
  return robotPose * relative;
}
} // namespace tessera::perception
