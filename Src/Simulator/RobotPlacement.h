// Which robot of a scene an app looks through and where it stands, from the options that
// simshot, tiledebug, perceptiondebug and simrecord share: --player TEAM:NUMBER (default
// 1:1), --pose X Y ROTATION (the scene's global frame, m and rad) and --head YAW PITCH (rad).
#pragma once

#include "Framework/CommandLine.h"
#include "Libs/Math/Pose2f.h"

#include <optional>
#include <string>

namespace tessera
{
class World;

/** The index of robot TEAM:NUMBER in `world`; an error naming the scene if it has none. */
int findSceneRobot(const World& world, int team, int number);

struct RobotPlacement
{
  int team = 1;
  int number = 1;
  struct Head
  {
    float yaw = 0.f, pitch = 0.f;
  };
  std::optional<Pose2f> pose; // absent: where the scene puts the robot
  std::optional<Head> head;   // absent: the head as it is

  /** Takes the three options from `line`; a malformed one is an error naming it. */
  static RobotPlacement take(CommandLine& line);
  /** Takes only --player (an app that moves the robot itself). */
  static RobotPlacement takePlayer(CommandLine& line);

  /** The robot's index in `world`; an error if the scene has no such robot. */
  int find(const World& world) const { return findSceneRobot(world, team, number); }
  /** Moves the robot to the pose and turns its head (within the NAO's joint limits), as given; returns its index. */
  int apply(World& world) const;
};
} // namespace tessera
