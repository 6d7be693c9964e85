// simrecord: records a log of one simulated robot running its module graph: the robot
// stands (or walks) where the scene puts it and sweeps its head, one cycle a camera frame
// at 30 Hz. Used by Util/recordRegressionLogs.sh to make the regression logs.
#include "Framework/App.h"
#include "Framework/Cycle.h"
#include "Platform/Log/Logger.h"
#include "Platform/Sim/SimulatedRobot.h"
#include "Representations/MotionControl/HeadMotionRequest.h"
#include "Representations/MotionControl/MotionRequest.h"
#include "Simulator/RobotPlacement.h"
#include "Simulator/Scene.h"

#include <cmath>
#include <iostream>

using namespace tessera;

namespace
{
const char* usage = "usage: simrecord SCENE.json --out LOG [--player TEAM:NUMBER] [--frames N] [--walk VX VY OMEGA]\n"
                    "                 [--config DIR --robot R --location L --scenario S]\n"
                    "Runs the selected configuration's module graph on one simulated robot that sweeps its\n"
                    "head (and walks, if asked) and records what logger.json names, a frame a cycle.\n"
                    "The location defaults to the one the scene names.\n";

int record(CommandLine& line)
{
  const ConfigOptions options = ConfigOptions::take(line.arguments());
  const std::string logFile = line.value("--out", "");
  const int frames = line.count("--frames", 30);
  const RobotPlacement placement = RobotPlacement::takePlayer(line);
  Pose2f walk;
  if(const auto speed = line.numbers("--walk", 3))
    walk = Pose2f(static_cast<float>((*speed)[2]), static_cast<float>((*speed)[0]), static_cast<float>((*speed)[1]));
  const std::string sceneFile = line.positional(1, 1).front();
  if(logFile.empty())
    throw CommandLineError("--out LOG is missing (see --help)");

  const Scene scene = loadScene(sceneFile, {}, options.root);
  const Config config = Config::fromOptions(options, scene.location);
  World world(scene);
  Renderer renderer(scene);
  const int index = placement.apply(world);
  const ModulesConfig modules = ModulesConfig::load(config);
  Cycle cycle(config, modules);
  SimulatedRobot robot(world, renderer, index, cycle.blackboard().get<CameraIntrinsics>());
  Logger logger(config, logFile,
                {{"app", "simrecord"}, {"scene", sceneFile}, {"player", {placement.team, placement.number}}});

  Blackboard requests; // what a behaviour would ask for: a head sweep and the walk
  const double frameTime = 1.0 / 30.0;
  for(int f = 0; f < frames; ++f)
  {
    const double t = f * frameTime;
    requests.provide<HeadMotionRequest>() = {0.9f * static_cast<float>(std::sin(0.8 * t)), 0.f, 2.f};
    requests.provide<MotionRequest>().walkSpeed = walk;
    robot.applyRequests(requests);
    while(world.time() < t - 1e-9)
      world.step();
    robot.writeFrame(cycle.blackboard(), CameraId::upper);
    cycle.run();
    logger.record(cycle.blackboard(), f);
  }
  std::cout << "simrecord: " << frames << " frames of robot " << placement.team << ":" << placement.number << " in "
            << sceneFile << " written to " << logFile << "\n";
  return exitSuccess;
}
} // namespace

int main(int argc, char** argv)
{
  return runApp(argc, argv, usage, record);
}
