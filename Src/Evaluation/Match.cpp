#include "Evaluation/Match.h"

#include "Evaluation/RobotRestart.h"
#include "Framework/Cycle.h"
#include "Framework/NonFinite.h"
#include "Modules/Infrastructure/GameControllerReceiver/GameControllerReceiver.h"
#include "Modules/Modeling/BackgroundMatcher/BackgroundMatcher.h"
#include "Platform/Log/Logger.h"
#include "Platform/Sim/SimulatedRobot.h"
#include "Representations/Communication/GameControllerInbox.h"
#include "Representations/Communication/TeamMessageInbox.h"
#include "Representations/Communication/TeamMessageOutbox.h"
#include "Representations/Configuration/FieldDimensions.h"
#include "Representations/Infrastructure/GroundTruthBall.h"
#include "Representations/Infrastructure/GroundTruthRobotPose.h"
#include "Representations/Modeling/RobotPose.h"
#include "Representations/Modeling/SideConfidence.h"
#include "Simulator/RendererPool.h"
#include "Simulator/SimulatedGameController.h"
#include "Simulator/TeamNetwork.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <sys/resource.h>
#include <thread>
#include <unistd.h>

namespace tessera
{
namespace
{
using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point from)
{
  return std::chrono::duration<double>(Clock::now() - from).count();
}

double cpuSeconds()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

/** The robots of the scene that play: the first `perTeam` of each team, in the scene's order. */
void keepPlayers(Scene& scene, int perTeam)
{
  if(perTeam <= 0)
    return;
  std::vector<SceneRobot> kept;
  int count[2] = {0, 0};
  for(const SceneRobot& r : scene.robots)
    if(count[r.team - 1] < perTeam)
    {
      kept.push_back(r);
      ++count[r.team - 1];
    }
  scene.robots = kept;
}

struct Player
{
  std::unique_ptr<Cycle> cycle;
  std::unique_ptr<SimulatedRobot> body;
  std::unique_ptr<Logger> logger;
  double renderTime = 0.0, cycleTime = 0.0; // s, as the thread that ran them measured them
};

/** Adds `times` (a cycle's, in execution order) to `sum`. */
void addModuleTimes(std::vector<Cycle::ModuleTime>& sum, const std::vector<Cycle::ModuleTime>& times)
{
  for(std::size_t m = 0; m < times.size(); ++m)
  {
    if(sum.size() <= m)
      sum.push_back({times[m].module, 0.0, 0});
    sum[m].seconds += times[m].seconds;
    sum[m].runs += times[m].runs;
  }
}

template <typename T> const T* find(const Blackboard& b)
{
  return b.contains(representationName<T>()) ? &b.get<T>() : nullptr;
}

/** What robot `index` sees in frame `f` and what its compass made of it (defaults where its graph has none). */
CameraSnapshot snapshotOf(const Blackboard& b, int index, const RobotFrame& f)
{
  CameraSnapshot s;
  s.valid = true;
  s.robot = index;
  s.time = f.time;
  s.image = b.get<Image>();
  if(const BackgroundTiles* tiles = find<BackgroundTiles>(b))
    s.tiles = *tiles;
  if(const TileHistograms* histograms = find<TileHistograms>(b))
    s.histograms = *histograms;
  if(const BackgroundModel* model = find<BackgroundModel>(b))
    s.model = *model;
  if(const OrientationPDF* pdf = find<OrientationPDF>(b))
    s.pdf = *pdf;
  s.truth = f.truth;
  s.estimate = f.estimate;
  return s;
}
} // namespace

std::vector<Disturbance> disturbancesOf(const std::vector<RefereeEvent>& events, int index)
{
  std::vector<Disturbance> result;
  for(const RefereeEvent& e : events)
  {
    if(e.robot != index)
      continue;
    if(e.type == RefereeEventType::fall)
      result.push_back({DisturbanceType::fall, e.time, e.end});
    else if(e.type == RefereeEventType::penalty)
      result.push_back({DisturbanceType::penalty, e.time, e.end});
    else if(e.type == RefereeEventType::placement)
      result.push_back({DisturbanceType::placement, e.time, e.time});
    else if(e.type == RefereeEventType::mirrorKidnap)
      result.push_back({DisturbanceType::mirrorKidnap, e.time, e.time});
    else if(e.type == RefereeEventType::restart)
      result.push_back({DisturbanceType::restart, e.time, e.time});
    else if(e.type == RefereeEventType::turnedGetUp)
    {
      // The fall it stood up from, ending now, is this kind of disturbance.
      for(auto d = result.rbegin(); d != result.rend(); ++d)
        if(d->type == DisturbanceType::fall && std::abs(d->end - e.time) < 1e-9)
        {
          d->type = DisturbanceType::turnedGetUp;
          break;
        }
    }
  }
  return result;
}

MatchResult runMatch(const MatchSetup& setup)
{
  MatchResult result;
  Scene scene = loadScene(setup.scene, {}, setup.configRoot);
  scene.seed = setup.seed;
  if(setup.rules)
    scene.match = *setup.rules;
  if(setup.duration)
    scene.match.duration = *setup.duration;
  if(setup.ambiguity && !scene.match.ambiguity.enabled)
  {
    scene.match.ambiguity = AmbiguityRules();
    scene.match.ambiguity.enabled = true;
  }
  validateLoaded(scene.match, setup.scene.string() + " (with the command line's options)", "match");
  keepPlayers(scene, setup.playersPerTeam);
  if(scene.robots.empty())
    throw std::invalid_argument(setup.scene.string() + ": has no robots to play a match with");

  const std::string location = setup.location.empty() ? scene.location : setup.location;
  for(const auto& [kind, name] : {std::pair<std::string, std::string>{"Robots", setup.robot},
                                  {"Locations", location},
                                  {"Scenarios", setup.scenario}})
    if(!std::filesystem::is_directory(setup.configRoot / kind / name))
      throw ConfigError((setup.configRoot / kind / name).string() +
                        ": no such configuration (available: " + folderNames(setup.configRoot / kind) + ")");
  Config config = Config::fromRoot(setup.configRoot, {setup.robot, location, setup.scenario});
  applyChanges(setup.parameterChanges, config);
  RobotDimensions dimensions;
  config.loadInto("robotDimensions", dimensions);

  result.scenario = setup.scenario;
  result.robotConfig = setup.robot;
  result.location = location;
  result.seed = setup.seed;
  result.teamNetwork = setup.teamNetwork;

  World world(scene, dimensions);
  Referee referee(world, setup.seed);
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  result.threads = std::clamp(setup.threads > 0 ? setup.threads : cores, 1, static_cast<int>(world.robots().size()));
  RendererPool renderers(result.threads, scene, dimensions);
  const ModulesConfig modules = ModulesConfig::load(config);

  SimulatedGameController gameController(referee, world);
  std::vector<int> teams;
  for(const SimulatedNao& nao : world.robots())
    teams.push_back(nao.team);
  TeamNetwork network(setup.teamNetwork, teams, setup.seed);

  std::vector<Player> players;
  for(std::size_t i = 0; i < world.robots().size(); ++i)
  {
    Player p;
    // Who the robot is, as a robot's own configuration says at a competition.
    Config playerConfig = config;
    GameControllerReceiverParameters identity;
    config.loadInto("gameControllerReceiver", identity);
    identity.teamNumber = world.robots()[i].team;
    identity.playerNumber = world.robots()[i].number;
    playerConfig.setOverride("gameControllerReceiver", nlohmann::json(identity));
    const std::array<int, 2> player = {world.robots()[i].team, world.robots()[i].number};
    if(std::find(setup.emptyModel.begin(), setup.emptyModel.end(), player) != setup.emptyModel.end())
    {
      BackgroundMatcherParameters matcher;
      config.loadInto("backgroundMatcher", matcher);
      matcher.loadModel = false;
      playerConfig.setOverride("backgroundMatcher", nlohmann::json(matcher));
    }
    p.cycle = std::make_unique<Cycle>(playerConfig, modules);
    p.cycle->measureModuleTimes(true);
    const Blackboard& b = p.cycle->blackboard();
    if(const FieldDimensions* f = find<FieldDimensions>(b))
      if(std::abs(f->fieldLength - scene.field.fieldLength) > 1e-3f ||
         std::abs(f->fieldWidth - scene.field.fieldWidth) > 1e-3f || f->goalColour != scene.field.goalColour)
        throw ConfigError("location '" + location + "' configures a " + std::to_string(f->fieldLength) + " x " +
                          std::to_string(f->fieldWidth) + " m field with " + enumName(f->goalColour) + " goals, but " +
                          setup.scene.string() + " has " + std::to_string(scene.field.fieldLength) + " x " +
                          std::to_string(scene.field.fieldWidth) + " m with " + enumName(scene.field.goalColour) +
                          "; select a matching location (--location)");
    p.body =
        std::make_unique<SimulatedRobot>(world, renderers.renderer(), static_cast<int>(i), b.get<CameraIntrinsics>());
    const SimulatedNao& nao = world.robots()[i];
    if(!setup.logDirectory.empty())
    {
      std::filesystem::create_directories(setup.logDirectory);
      p.logger = std::make_unique<Logger>(
          config, setup.logDirectory / ("team" + std::to_string(nao.team) + "-" + std::to_string(nao.number) + ".log"),
          nlohmann::json{{"app", "simmatch"},
                         {"scene", setup.scene.string()},
                         {"scenario", setup.scenario},
                         {"seed", setup.seed},
                         {"player", {nao.team, nao.number}}});
    }
    players.push_back(std::move(p));
    result.robots.push_back({nao.team, nao.number, {}});
  }

  const double duration = scene.match.duration;
  // Room for every robot's per-frame records up front (up to an hour's): grown by doubling, all robots' records
  // were copied at the same frames, and the heap kept the buffers they left (a 10-minute soak of ten robots grew in
  // steps at 2.3, 4.5 and 9.1 minutes, 2.5 MB a minute in all where the records are 1.3).
  const std::size_t expectedFrames = static_cast<std::size_t>(std::min(duration, 3600.0) * setup.frameRate) + 1;
  for(MatchRobot& robot : result.robots)
    robot.track.frames.reserve(expectedFrames);
  const double snapshotTime = setup.snapshotTime >= 0.0 ? setup.snapshotTime : 0.5 * duration;
  int bestTiles = -1; // the fallback snapshot: the frame with the most tiles
  bool snapshotTaken = false;
  std::vector<double> nextCameraSample(players.size(), 0.0); // s, per robot
  const auto start = Clock::now();
  const double cpuStart = cpuSeconds();
  double lastProgress = -1.0;
  // The robots' part of a frame, side by side: it only reads the world and the referee, and
  // each robot writes only its own blackboard, body and noise generator. What a robot asks
  // for is applied after all have run (and acts from the next step on in any case), so every
  // robot sees the world as physics left it, whatever the number of threads.
  const RendererPool::Job robotFrame = [&](std::size_t i, Renderer& renderer)
  {
    Player& p = players[i];
    Blackboard& b = p.cycle->blackboard();
    const auto render = Clock::now();
    p.body->writeFrame(b, CameraId::upper, renderer);
    p.renderTime += seconds(render);
    const auto cycle = Clock::now();
    p.cycle->run();
    p.cycleTime += seconds(cycle);
  };
  // The module times of cycles replaced by a restart, per player.
  std::vector<std::vector<Cycle::ModuleTime>> restartedTimes(players.size());
  std::size_t eventsSeen = 0;
  for(std::int64_t frame = 0; !referee.finished(); ++frame)
  {
    const double t = static_cast<double>(frame) / setup.frameRate;
    const auto physics = Clock::now();
    while(world.time() < t - 1e-9 && !referee.finished())
    {
      referee.prepareStep();
      world.step();
      referee.update();
    }
    result.physicsTime += seconds(physics);
    if(referee.finished())
      break;
    for(; eventsSeen < referee.events().size(); ++eventsSeen)
      if(const RefereeEvent& e = referee.events()[eventsSeen]; e.type == RefereeEventType::restart)
      {
        Player& p = players[static_cast<std::size_t>(e.robot)];
        addModuleTimes(restartedTimes[static_cast<std::size_t>(e.robot)], p.cycle->moduleTimes());
        const std::string ring = "tessera-ring-" + std::to_string(getpid()) + "-" + std::to_string(e.robot) + ".json";
        p.cycle = restartedCycle(*p.cycle, modules, std::filesystem::temp_directory_path() / ring);
        p.cycle->measureModuleTimes(true);
      }
    // What the GameController and the teammates sent, through the decoders a robot uses at a
    // competition where its configuration has them; else the referee's word as it is.
    const std::vector<std::uint8_t> packet = gameController.packet();
    for(std::size_t i = 0; i < players.size(); ++i)
    {
      Blackboard& b = players[i].cycle->blackboard();
      if(b.contains(representationName<GameControllerInbox>()))
        b.provide<GameControllerInbox>().datagrams = {Datagram{packet, "simulator"}};
      else if(b.contains(representationName<GameState>()))
        b.provide<GameState>() = referee.gameState(static_cast<int>(i));
      if(b.contains(representationName<TeamMessageInbox>()))
      {
        std::vector<Datagram>& inbox = b.provide<TeamMessageInbox>().datagrams;
        inbox.clear();
        for(std::vector<std::uint8_t>& bytes : network.receive(static_cast<int>(i), world.time()))
        {
          inbox.push_back(Datagram{std::move(bytes), "simulator"});
          ++gameController.count(world.robots()[i].team).delivered;
        }
      }
    }
    const auto robots = Clock::now();
    renderers.run(players.size(), robotFrame);
    result.robotsTime += seconds(robots);
    for(std::size_t i = 0; i < players.size(); ++i)
    {
      Player& p = players[i];
      Blackboard& b = p.cycle->blackboard();
      p.body->applyRequests(b);
      if(const TeamMessageOutbox* out = find<TeamMessageOutbox>(b); out && out->send)
      {
        const int team = world.robots()[i].team;
        gameController.teamMessageSent(team, out->bytes.size());
        gameController.count(team).lost += network.broadcast(static_cast<int>(i), out->bytes, world.time());
      }
      if(p.logger)
        p.logger->record(b, frame);
      if(setup.checkFinite)
        if(const std::string where = nonFiniteOnBlackboard(b); !where.empty())
          throw std::runtime_error("robot " + std::to_string(world.robots()[i].team) + ":" +
                                   std::to_string(world.robots()[i].number) + ", frame " + std::to_string(frame) +
                                   " (" + std::to_string(world.time()) + " s): " + where + " is NaN or infinite");
      ++result.frames;

      RobotFrame f;
      f.time = world.time();
      f.phase = referee.phase();
      f.penalized = referee.penalized(static_cast<int>(i));
      const GroundTruthRobotPose& truth = b.get<GroundTruthRobotPose>();
      f.truth = truth.pose;
      f.upright = truth.upright;
      f.ball = b.get<GroundTruthBall>().position;
      if(const RobotPose* pose = find<RobotPose>(b))
      {
        f.estimate = pose->pose;
        f.estimateValid = pose->isValid;
      }
      if(const SideConfidence* side = find<SideConfidence>(b))
        f.sideConfidence = side->confidence;
      const OrientationPDF* pdf = find<OrientationPDF>(b);
      if(pdf)
      {
        f.compassValid = pdf->isValid;
        f.compassTiles = pdf->tilesUsed;
        f.compassPeak = pdf->peak;
        f.compassTrueMass = massNear(pdf->density, f.truth.rotation);
      }
      result.robots[i].track.frames.push_back(f);

      // The camera figure: robot 0's first good frame after snapshotTime, else its frame with the most tiles.
      if(i == 0 && !snapshotTaken && pdf && f.phase == GamePhase::playing && !f.penalized && f.compassValid &&
         find<BackgroundTiles>(b) && find<TileHistograms>(b) && find<BackgroundModel>(b))
      {
        snapshotTaken = f.time >= snapshotTime && f.compassTiles >= setup.statistics.minCompassTiles;
        if(snapshotTaken || f.compassTiles > bestTiles)
        {
          bestTiles = f.compassTiles;
          result.snapshot = snapshotOf(b, static_cast<int>(i), f);
        }
      }
      if(setup.cameraSample && setup.cameraSampleInterval > 0.0 && !f.penalized && f.time >= nextCameraSample[i] - 1e-9)
      {
        setup.cameraSample(snapshotOf(b, static_cast<int>(i), f));
        const double interval = setup.cameraSampleInterval;
        nextCameraSample[i] = (std::floor(f.time / interval + 1e-9) + 1.0) * interval;
      }
    }
    if(setup.progress && world.time() - lastProgress >= 0.5)
    {
      lastProgress = world.time();
      setup.progress(world.time(), duration);
    }
  }
  result.wallTime = seconds(start);
  // Every robot runs the same graph, so the modules line up.
  for(std::size_t i = 0; i < players.size(); ++i)
  {
    result.renderTime += players[i].renderTime;
    result.cycleTime += players[i].cycleTime;
    addModuleTimes(result.moduleTimes, players[i].cycle->moduleTimes());
    addModuleTimes(result.moduleTimes, restartedTimes[i]);
  }
  result.cpuTime = cpuSeconds() - cpuStart;
  result.simulatedTime = world.time();
  if(setup.progress)
    setup.progress(world.time(), duration);

  result.events = referee.events();
  for(std::size_t i = 0; i < result.robots.size(); ++i)
    result.robots[i].track.disturbances = disturbancesOf(result.events, static_cast<int>(i));
  for(int team = 1; team <= 2; ++team)
  {
    result.score[team - 1] = referee.score(team);
    result.ownGoals[team - 1] = referee.ownGoals(team);
  }
  for(int team = 1; team <= 2; ++team)
    result.teamCommunication[static_cast<std::size_t>(team - 1)] = gameController.count(team);
  result.scene = scene;
  return result;
}
} // namespace tessera
