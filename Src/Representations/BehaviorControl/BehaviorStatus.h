// What the behaviour does this frame: the robot's role, its current activity and where it
// is heading (own team's field frame, as the robot believes it). For reports and logs.
#pragma once

#include "Framework/Representation.h"
#include "Libs/Math/Pose2f.h"

namespace tessera
{
enum class Role
{
  none, // before the behaviour first ran
  keeper,
  striker,
  defender,
  supporter
};
TESSERA_ENUM(Role, {Role::none, "none"}, {Role::keeper, "keeper"}, {Role::striker, "striker"},
             {Role::defender, "defender"}, {Role::supporter, "supporter"})

enum class Activity
{
  standing,          // zero speed: the game phase or a penalty says so, or the target is reached
  localizing,        // no pose estimate yet: turning on the spot to see the field
  searchingBall,     // the ball is not known: turning on the spot
  walkingToPosition, // to a kick-off position (READY) or a role's position (PLAYING)
  goingAroundBall,   // on a circle around the ball, to get behind it
  approachingBall,   // behind the ball, walking to the kick pose
  kicking,           // the ball lies in front of the feet and the kick aims at the goal
  dribbling,         // walking the ball to the front of the goal (no shot from where it lies)
  guardingGoal,      // keeper: on the line between the ball and the own goal
  blocking           // keeper: in the path of a ball rolling at the own goal
};
TESSERA_ENUM(Activity, {Activity::standing, "standing"}, {Activity::localizing, "localizing"},
             {Activity::searchingBall, "searchingBall"}, {Activity::walkingToPosition, "walkingToPosition"},
             {Activity::goingAroundBall, "goingAroundBall"}, {Activity::approachingBall, "approachingBall"},
             {Activity::kicking, "kicking"}, {Activity::dribbling, "dribbling"},
             {Activity::guardingGoal, "guardingGoal"}, {Activity::blocking, "blocking"})

struct BehaviorStatus
{
  Role role = Role::none;
  Activity activity = Activity::standing;
  Pose2f target;          // where the robot walks to, field frame; its rotation is the heading wanted there
  bool hasTarget = false; // false while standing, searching or localizing
};
TESSERA_REPRESENTATION(BehaviorStatus, role, activity, target, hasTarget)
} // namespace tessera
