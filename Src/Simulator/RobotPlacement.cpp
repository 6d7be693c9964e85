#include "Simulator/RobotPlacement.h"

#include "Simulator/World.h"

#include <algorithm>

namespace tessera
{
RobotPlacement RobotPlacement::takePlayer(CommandLine& line)
{
  RobotPlacement placement;
  if(const std::optional<std::string> player = line.option("--player"))
  {
    const std::size_t colon = player->find(':');
    if(colon == std::string::npos)
      throw CommandLineError("--player wants TEAM:NUMBER, e.g. 1:2, not '" + *player + "'");
    placement.team = toCount("--player", player->substr(0, colon), 1);
    placement.number = toCount("--player", player->substr(colon + 1), 1);
  }
  return placement;
}

RobotPlacement RobotPlacement::take(CommandLine& line)
{
  RobotPlacement placement = takePlayer(line);
  if(const auto pose = line.numbers("--pose", 3))
    placement.pose =
        Pose2f(static_cast<float>((*pose)[2]), static_cast<float>((*pose)[0]), static_cast<float>((*pose)[1]));
  if(const auto head = line.numbers("--head", 2))
    placement.head = Head{static_cast<float>((*head)[0]), static_cast<float>((*head)[1])};
  return placement;
}

int findSceneRobot(const World& world, int team, int number)
{
  const int index = world.findRobot(team, number);
  if(index < 0)
    throw std::invalid_argument(world.scene().name + ": has no robot " + std::to_string(team) + ":" +
                                std::to_string(number));
  return index;
}

int RobotPlacement::apply(World& world) const
{
  const int index = find(world);
  if(pose)
    world.placeRobot(index, *pose);
  SimulatedNao& robot = world.robots()[static_cast<std::size_t>(index)];
  if(head)
  {
    robot.command.headYaw = robot.headYaw = std::clamp(head->yaw, NaoHeadLimits::minYaw, NaoHeadLimits::maxYaw);
    robot.command.headPitch = robot.headPitch =
        std::clamp(head->pitch, NaoHeadLimits::minPitch, NaoHeadLimits::maxPitch);
  }
  return index;
}
} // namespace tessera
