// simrecord: records a log of one simulated robot running its module graph: the robot
// stands (or walks) where the scene puts it and sweeps its head, one cycle a camera frame
// at 30 Hz. Used by Util/recordRegressionLogs.sh to make the regression logs.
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
                    "head (and walks, if asked) and records what logger.json names, a frame a cycle.\n";
} // namespace

int main(int argc, char** argv)
{
  std::vector<std::string> args(argv + 1, argv + argc);
  try
  {
    const Config config = Config::fromCommandLine(args);
    std::string sceneFile, logFile;
    int team = 1, number = 1, frames = 30;
    Pose2f walk;
    for(std::size_t i = 0; i < args.size(); ++i)
    {
      const std::string& arg = args[i];
      auto value = [&]() -> std::string {
        if(i + 1 >= args.size())
          throw std::invalid_argument(arg + " needs a value");
        return args[++i];
      };
      if(arg == "--help" || arg == "-h")
      {
        std::cout << usage;
        return 0;
      }
      else if(arg == "--out")
        logFile = value();
      else if(arg == "--frames")
        frames = std::stoi(value());
      else if(arg == "--player")
      {
        const std::string player = value();
        const std::size_t colon = player.find(':');
        if(colon == std::string::npos)
          throw std::invalid_argument("--player wants TEAM:NUMBER, e.g. 1:2");
        team = std::stoi(player.substr(0, colon));
        number = std::stoi(player.substr(colon + 1));
      }
      else if(arg == "--walk")
      {
        const float vx = std::stof(value()), vy = std::stof(value()), omega = std::stof(value());
        walk = Pose2f(omega, vx, vy);
      }
      else if(!arg.empty() && arg[0] != '-' && sceneFile.empty())
        sceneFile = arg;
      else
        throw std::invalid_argument("unknown argument '" + arg + "'\n" + usage);
    }
    if(sceneFile.empty() || logFile.empty())
      throw std::invalid_argument(usage);

    const Scene scene = loadScene(sceneFile);
    World world(scene);
    Renderer renderer(scene);
    const int index = world.findRobot(team, number);
    if(index < 0)
      throw std::invalid_argument(sceneFile + ": has no robot " + std::to_string(team) + ":" + std::to_string(number));
    const ModulesConfig modules = ModulesConfig::load(config);
    Cycle cycle(config, modules);
    SimulatedRobot robot(world, renderer, index, cycle.blackboard().get<CameraIntrinsics>(), modules.platform);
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
