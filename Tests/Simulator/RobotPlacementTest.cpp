#include "Simulator/RobotPlacement.h"

#include "Simulator/Scene.h"
#include "Simulator/World.h"

#include <gtest/gtest.h>

namespace tessera
{
TEST(RobotPlacement, TakesItsOptionsAndLeavesTheRest)
{
  CommandLine line(std::vector<std::string>{"scene.json", "--player", "2:3", "--pose", "1", "-2", "0.5", "--head", "3",
                                            "-0.1", "--out", "x"});
  const RobotPlacement placement = RobotPlacement::take(line);
  EXPECT_EQ(placement.team, 2);
  EXPECT_EQ(placement.number, 3);
  ASSERT_TRUE(placement.pose);
  EXPECT_FLOAT_EQ(placement.pose->translation.x(), 1.f);
  EXPECT_FLOAT_EQ(placement.pose->translation.y(), -2.f);
  EXPECT_FLOAT_EQ(placement.pose->rotation, 0.5f);
  ASSERT_TRUE(placement.head);
  EXPECT_FLOAT_EQ(placement.head->yaw, 3.f);
  EXPECT_FLOAT_EQ(placement.head->pitch, -0.1f);
  EXPECT_EQ(line.arguments(), (std::vector<std::string>{"scene.json", "--out", "x"}));

  CommandLine none(std::vector<std::string>{});
  const RobotPlacement defaults = RobotPlacement::take(none);
  EXPECT_EQ(defaults.team, 1);
  EXPECT_EQ(defaults.number, 1);
  EXPECT_FALSE(defaults.pose);
  EXPECT_FALSE(defaults.head);
}

TEST(RobotPlacement, AMalformedPlayerIsAnErrorNamingTheOption)
{
  for(const char* player : {"2", "a:1", "1:0"})
  {
    CommandLine line(std::vector<std::string>{"--player", player});
    try
    {
      RobotPlacement::take(line);
      ADD_FAILURE() << player;
    }
    catch(const CommandLineError& e)
    {
      EXPECT_EQ(std::string(e.what()).rfind("--player wants ", 0), 0u) << e.what();
    }
  }
}

TEST(RobotPlacement, MovesTheRobotAndTurnsItsHeadWithinTheJointLimits)
{
  const Scene scene = loadScene(TESSERA_SOURCE_DIR "/Scenes/Lab2012.json");
  World world(scene);
  RobotPlacement placement{2, 3, Pose2f(0.5f, 1.f, -2.f), RobotPlacement::Head{3.f, -0.1f}};
  const int index = placement.apply(world);
  ASSERT_EQ(index, world.findRobot(2, 3));
  const SimulatedNao& robot = world.robots()[static_cast<std::size_t>(index)];
  EXPECT_FLOAT_EQ(robot.pose.translation.x(), 1.f);
  EXPECT_FLOAT_EQ(robot.pose.translation.y(), -2.f);
  EXPECT_FLOAT_EQ(robot.pose.rotation, 0.5f);
  EXPECT_FLOAT_EQ(robot.headYaw, NaoHeadLimits::maxYaw); // 3 rad is beyond the NAO's 2.0857
  EXPECT_FLOAT_EQ(robot.headPitch, -0.1f);
  EXPECT_FLOAT_EQ(robot.command.headYaw, NaoHeadLimits::maxYaw); // and it stays there when the world steps

  // Without a pose or head, the robot stays where the scene put it.
  const Pose2f start = world.robots()[static_cast<std::size_t>(world.findRobot(1, 2))].pose;
  RobotPlacement standing;
  standing.number = 2;
  EXPECT_EQ(standing.apply(world), world.findRobot(1, 2));
  EXPECT_FLOAT_EQ(world.robots()[static_cast<std::size_t>(world.findRobot(1, 2))].pose.translation.x(),
                  start.translation.x());

  try
  {
    findSceneRobot(world, 3, 1);
    ADD_FAILURE() << "no robot 3:1";
  }
  catch(const std::invalid_argument& e)
  {
    EXPECT_STREQ(e.what(), "Lab2012: has no robot 3:1");
  }
}
} // namespace tessera
