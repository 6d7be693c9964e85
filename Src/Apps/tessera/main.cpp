// tessera: the robot's program. Runs the module cycle on a NAO, one cycle a camera frame,
// with the configuration in the Config folder beside its bin folder; or replays a log
// through the same cycle (--replay), e.g. the cross-built binary on a desktop under qemu.
#include "Framework/App.h"
#include "Framework/Cycle.h"
#include "Modules/Infrastructure/GameControllerReceiver/GameControllerReceiver.h"
#include "Modules/Modeling/BackgroundMatcher/BackgroundMatcher.h"
#include "Modules/Modeling/SelfLocator/SelfLocator.h"
#include "Platform/Log/Expectations.h"
#include "Platform/Log/LogReplay.h"
#include "Platform/Log/Logger.h"
#include "Platform/Nao/NaoRobot.h"
#include "Platform/Nao/SplNetwork.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Infrastructure/GameState.h"

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <optional>
#include <thread>

using namespace tessera;

namespace
{
const char* usage = "usage: tessera [options]               run the cycle on the robot (cameras, LoLA)\n"
                    "       tessera --replay LOG [options]  run the cycle on a recorded log instead\n"
                    "  --record LOG     record what logger.json names, a frame a cycle\n"
                    "  --expect FILE    with --replay: compare with regression expectations (exit 1: differ)\n"
                    "  --frames N       stop after N cycles\n"
                    "  --camera C       upper (default), lower, or both (alternately, a cycle each)\n"
                    "  --no-lola        no joint or inertial sensors (NAO V4/V5, camera tests): head straight\n"
                    "  --no-save-model  do not save the learned background model (saved by default on the robot)\n"
                    "  --pose X Y ROT   where the robot was placed (m, m, rad; own field frame): the SelfLocator\n"
                    "                   starts there, sure of the side, so the compass learns from the start\n"
                    "  --no-camera      no cameras either: cycles paced by the clock at naoPlatform.json's frame rate\n"
                    "                   (with --scenario GameController: the network alone, e.g. on a desktop)\n"
                    "  --no-network     neither GameController nor team messages (else UDP as splNetwork.json says)\n"
                    "  --gc-port N --gc-return-port N --team-port-base N   instead of splNetwork.json's ports\n"
                    "                   (3838, 3939, 10000 + team number)\n"
                    "  --config DIR --robot R --location L --scenario S   the configuration; by default Config/\n"
                    "                   beside bin/, else ./Config; a replay defaults to the log's selection\n";

// A signal reaches the whole process, so its flag is the one process-wide state here.
volatile std::sig_atomic_t stopRequested = 0;
void requestStop(int)
{
  stopRequested = 1;
}

/** Config/ beside the binary's folder (the deployed layout ~/bin/tessera, ~/Config), else "". */
std::string configBesideBinary()
{
  std::error_code error;
  const std::filesystem::path binary = std::filesystem::read_symlink("/proc/self/exe", error);
  if(error)
    return "";
  for(const std::filesystem::path& candidate :
      {binary.parent_path().parent_path() / "Config", binary.parent_path() / "Config"})
    if(std::filesystem::is_regular_file(candidate / "settings.json", error))
      return candidate.string();
  return "";
}

int runRobot(CommandLine& line)
{
  const std::string replayFile = line.value("--replay", "");
  const std::string recordFile = line.value("--record", "");
  const std::string expectFile = line.value("--expect", "");
  const int maxFrames = line.count("--frames", -1, 0); // -1: until stopped
  NaoRobotOptions options;
  const std::string camera = line.choice("--camera", {"upper", "lower", "both"}, "upper");
  if(camera == "upper")
    options.cameras = {CameraId::upper};
  else if(camera == "lower")
    options.cameras = {CameraId::lower};
  else
    options.cameras = {CameraId::upper, CameraId::lower};
  options.lola = !line.flag("--no-lola");
  const bool withCameras = !line.flag("--no-camera");
  const bool network = !line.flag("--no-network");
  const int gcPort = line.count("--gc-port", 0, 1);
  const int returnPort = line.count("--gc-return-port", 0, 1);
  const int teamPortBase = line.count("--team-port-base", 0, 1);
  const bool saveModel = !line.flag("--no-save-model");
  std::optional<Pose2f> placedAt;
  if(const auto pose = line.numbers("--pose", 3))
    placedAt = Pose2f(normalizeAngle(static_cast<float>((*pose)[2])), static_cast<float>((*pose)[0]),
                      static_cast<float>((*pose)[1]));
  std::vector<std::string> configArgs;
  for(const char* option : {"--config", "--robot", "--location", "--scenario"})
    if(const auto value = line.option(option))
      configArgs.insert(configArgs.end(), {option, *value});
  line.positional(0, 0);
  if(!expectFile.empty() && replayFile.empty())
    throw CommandLineError("--expect compares a replay: it needs --replay LOG");

  // The configuration: Config/ beside bin/ unless --config says otherwise; a replay
  // defaults to the log's robot, location and scenario; the command line wins.
  std::vector<std::string> selection;
  if(std::find(configArgs.begin(), configArgs.end(), "--config") == configArgs.end())
    if(const std::string beside = configBesideBinary(); !beside.empty())
      selection = {"--config", beside};
  selection.insert(selection.end(), configArgs.begin(), configArgs.end());
  std::string note;
  const Config config = replayFile.empty() ? Config::fromCommandLine(selection)
                                           : replayConfig(LogReader(replayFile).header(), selection, &note);
  if(!note.empty())
    std::cerr << "tessera: note: " << note << "\n";

  std::signal(SIGINT, requestStop);
  std::signal(SIGTERM, requestStop);
  long long cycles = 0;
  auto more = [&] { return !stopRequested && (maxFrames < 0 || cycles < maxFrames); };
  if(!replayFile.empty())
  {
    LogReplay replay(replayFile, config);
    if(!replay.log().damage().empty())
      std::cerr << "tessera: warning: " << replay.log().damage() << "\n";
    std::unique_ptr<Logger> logger;
    if(!recordFile.empty())
    {
      refuseToOverwrite(replayFile, recordFile);
      logger = std::make_unique<Logger>(replay.cycle().config(), recordFile,
                                        nlohmann::json{{"app", "tessera"}, {"replay", replayFile}});
    }
    std::optional<ExpectationCheck> expected;
    if(!expectFile.empty())
      expected.emplace(expectFile);
    while(more() && replay.step())
    {
      ++cycles;
      const Blackboard& blackboard = replay.cycle().blackboard();
      if(logger)
        logger->record(blackboard, replay.currentFrame().frame);
      if(expected)
        expected->check(static_cast<std::size_t>(cycles - 1), replay.currentFrame().frame, blackboard, std::cout);
    }
    std::cout << "tessera: replayed " << cycles << " of " << replay.frameCount() << " frames of " << replayFile << "\n";
    if(!expected)
      return exitSuccess;
    return expected->finish(static_cast<std::size_t>(cycles), std::cout) ? exitSuccess : exitOutputsDiffer;
  }

  // The robot keeps what it learns: BackgroundMatcher saves its knowledge base (per
  // location, below the configuration root), whatever else its parameters say.
  Config robotConfig = config;
  if(saveModel)
  {
    BackgroundMatcherParameters matcher;
    config.loadInto("backgroundMatcher", matcher);
    matcher.saveModel = true;
    robotConfig.setOverride("backgroundMatcher", nlohmann::json(matcher));
  }
  // Placed by hand (--pose): the localization starts there instead of on the side lines.
  if(placedAt)
  {
    SelfLocatorParameters locator;
    config.loadInto("selfLocator", locator);
    locator.filter.initialPlacement = InitialPlacement::startPose;
    locator.filter.startPose = *placedAt;
    robotConfig.setOverride("selfLocator", nlohmann::json(locator));
  }
  Cycle cycle(robotConfig);
  Blackboard& blackboard = cycle.blackboard();
  NaoPlatformParameters parameters;
  config.loadInto("naoPlatform", parameters);
  std::unique_ptr<NaoRobot> robot;
  if(withCameras)
    robot = std::make_unique<NaoRobot>(parameters, blackboard.get<CameraIntrinsics>(),
                                       blackboard.get<RobotDimensions>(), options);
  std::unique_ptr<SplNetwork> spl;
  if(network)
  {
    SplNetworkParameters ports;
    config.loadInto("splNetwork", ports);
    ports.gameControllerPort = gcPort > 0 ? gcPort : ports.gameControllerPort;
    ports.returnPort = returnPort > 0 ? returnPort : ports.returnPort;
    ports.teamPortBase = teamPortBase > 0 ? teamPortBase : ports.teamPortBase;
    GameControllerReceiverParameters identity;
    config.loadInto("gameControllerReceiver", identity);
    spl = std::make_unique<SplNetwork>(ports, identity.teamNumber);
  }
  std::unique_ptr<Logger> logger;
  if(!recordFile.empty())
  {
    // Where the robot's clock started in wall-clock time, so that a table of true poses stamped
    // so (motion capture) joins the log's frames (compasseval --log --truth --truth-offset epoch).
    nlohmann::json recordedWith = {{"app", "tessera"}};
    if(robot)
      recordedWith["epochAtStart"] = robot->epochAtStart();
    logger = std::make_unique<Logger>(config, recordFile, recordedWith);
  }
  std::cout << "tessera: robot " << config.selection().robot << ", location " << config.selection().location
            << ", scenario " << config.selection().scenario << " (" << config.root().string() << "); "
            << (robot ? robot->describe() : "no cameras, " + std::to_string(parameters.frameRate) + " cycles a second")
            << "; " << (spl ? spl->describe() : "no network")
            << (saveModel ? "; the background model is saved" : "; the background model is not saved") << std::endl;
  // Without cameras the clock paces the cycles and the platform writes only the time.
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const auto period = std::chrono::duration<double>(1.0 / std::max(1, parameters.frameRate));
  std::optional<std::pair<GamePhase, bool>> reported; // the phase and penalty last printed
  while(more())
  {
    if(robot)
      robot->writeFrame(blackboard);
    else
    {
      std::this_thread::sleep_until(start + std::chrono::duration_cast<Clock::duration>(period * cycles));
      blackboard.provide<FrameInfo>() = FrameInfo{std::chrono::duration<double>(Clock::now() - start).count(), cycles};
    }
    if(spl)
      spl->receive(blackboard);
    cycle.run();
    if(logger)
      logger->record(blackboard, blackboard.get<FrameInfo>().frame);
    if(robot)
      robot->applyRequests(blackboard);
    if(spl)
      spl->send(blackboard);
    // What the GameController said, when it changes: the first sign on a robot that its packets arrive.
    if(blackboard.contains(representationName<GameState>()))
      if(const GameState& state = blackboard.get<GameState>(); reported != std::pair(state.phase, state.penalized))
      {
        reported = std::pair(state.phase, state.penalized);
        std::cout << "tessera: game state " << enumName(state.phase) << (state.penalized ? ", penalized" : "")
                  << std::endl;
      }
    ++cycles;
  }
  std::cout << "tessera: stopped after " << cycles << " cycles" << std::endl;
  return exitSuccess;
}
} // namespace

int main(int argc, char** argv)
{
  return runApp(argc, argv, usage, runRobot);
}
