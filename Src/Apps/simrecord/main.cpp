// simrecord: records a log of one simulated robot running its module graph: the robot
// stands (or walks) where the scene puts it and sweeps its head, one cycle a camera frame
// at 30 Hz. Used by Util/recordRegressionLogs.sh to make the regression logs.
#include "Framework/CommandLine.h"
#include "Framework/Cycle.h"
#include "Platform/Log/Logger.h"
#include "Platform/Sim/SimulatedRobot.h"
#include "Representations/MotionControl/HeadMotionRequest.h"
#include "Representations/MotionControl/MotionRequest.h"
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
} // namespace

int main(int argc, char** argv)
{
  try
  {
    CommandLine line(argc, argv);
    if(line.flag("--help") || line.flag("-h"))
    {
      std::cout << usage;
      return 0;
    }
    const ConfigOptions options = ConfigOptions::take(line.arguments());
    const std::string logFile = line.value("--out", "");
    const int frames = static_cast<int>(line.number("--frames", 30));
    int team = 1, number = 1;
    if(const auto player = line.option("--player"))
    {
      const std::size_t colon = player->find(':');
      if(colon == std::string::npos)
        throw CommandLineError("--player wants TEAM:NUMBER, e.g. 1:2");
      team = std::stoi(player->substr(0, colon));
      number = std::stoi(player->substr(colon + 1));
    }
    Pose2f walk;
    if(const auto speed = line.numbers("--walk", 3))
      walk = Pose2f(static_cast<float>((*speed)[2]), static_cast<float>((*speed)[0]), static_cast<float>((*speed)[1]));
    const std::string sceneFile = line.positional(1, 1).front();
    if(logFile.empty())
      throw CommandLineError(std::string("--out LOG is missing\n") + usage);

    const Scene scene = loadScene(sceneFile, {}, options.root);
    const Config config = Config::fromOptions(options, scene.location);
    World world(scene);
    Renderer renderer(scene);
    const int index = world.findRobot(team, number);
    if(index < 0)
      throw std::invalid_argument(sceneFile + ": has no robot " + std::to_string(team) + ":" + std::to_string(number));
    const ModulesConfig modules = ModulesConfig::load(config);
    Cycle cycle(config, modules);
    SimulatedRobot robot(world, renderer, index, cycle.blackboard().get<CameraIntrinsics>());
    Logger logger(config, logFile, {{"app", "simrecord"}, {"scene", sceneFile}, {"player", {team, number}}});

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
    std::cout << "simrecord: " << frames << " frames of robot " << team << ":" << number << " in " << sceneFile
              << " written to " << logFile << "\n";
    return 0;
  }
  catch(const std::exception& e)
  {
    std::cerr << "simrecord: " << e.what() << "\n";
    return 1;
  }
}
