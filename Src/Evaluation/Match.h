// One headless simulated match: a World stepped at 10 ms with its Referee, and for each
// robot its own Cycle (module graph of the selected scenario) fed by a SimulatedRobot at
// 30 Hz from the upper camera, plus its GameState from the referee. Each frame, after the
// physics, the robots render and run their cycles side by side on a few threads, each thread
// with a Renderer of its own (RendererPool); then, in robot order, their requests go to the
// bodies and the frame is recorded. Every robot sees the world as the physics left it, so
// the results are the same for any number of threads.
// A referee's restart event restarts that robot's software (RobotRestart.h) before its next frame.
// Records what the statistics need each frame (MatchStatistics.h) and, on request, a log
// per robot, the moment for the camera figure and camera samples for the viewer. A match
// owns everything it uses, so matches can run side by side in separate processes.
#pragma once

#include "Evaluation/MatchStatistics.h"
#include "Framework/Cycle.h"
#include "Framework/ParameterChanges.h"
#include "Representations/Infrastructure/Image.h"
#include "Representations/Modeling/BackgroundModel.h"
#include "Representations/Modeling/OrientationPDF.h"
#include "Representations/Perception/BackgroundTiles.h"
#include "Representations/Perception/TileHistograms.h"
#include "Simulator/Referee.h"
#include "Simulator/Scene.h"
#include "Simulator/SimulatedGameController.h"
#include "Simulator/TeamNetwork.h"

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace tessera
{
/** What a robot saw at one moment: the picture beside the knowledge base (the paper's Fig. 3). */
struct CameraSnapshot
{
  bool valid = false;
  int robot = -1; // index into MatchResult::robots
  double time = 0.0;
  Image image;
  BackgroundTiles tiles;
  TileHistograms histograms;
  BackgroundModel model;
  OrientationPDF pdf;
  Pose2f truth, estimate; // team frame
};

struct MatchSetup
{
  std::filesystem::path scene; // Scenes/*.json
  std::filesystem::path configRoot = "Config";
  std::string robot = "Default";      // Config/Robots/<robot>
  std::string location;               // "": the one the scene names
  std::string scenario = "Default";   // Config/Scenarios/<scenario>
  std::optional<MatchRules> rules;    // instead of the scene's match section
  std::optional<float> duration;      // s, instead of the (scene's or given) rules' duration
  bool ambiguity = false;             // ambiguity events: the rules' own if they are on, else the default mix
  std::uint32_t seed = 1;             // replaces the scene's seed (world and referee)
  int playersPerTeam = 0;             // > 0: only the first that many robots of each team in the scene
  double frameRate = 30.0;            // Hz of the upper camera, one cycle a frame
  int threads = 0;                    // robots run side by side on this many threads; 0: one a core
  std::filesystem::path logDirectory; // not empty: a log per robot (Logger, logger.json's selection)
  ParameterChanges parameterChanges;  // --set / --set-file, over the configuration's files
  bool checkFinite = false;           // each frame, every robot's blackboard: a NaN or infinity is an error
  StatisticsParameters statistics;
  TeamNetworkParameters teamNetwork; // loss and delay of the teams' messages
  // (team, number) of robots that start without a learned background: their BackgroundMatcher loads no
  // model (a robot new to the venue, or whose file was lost), while the others load theirs.
  std::vector<std::array<int, 2>> emptyModel;
  double snapshotTime = -1.0; // s, camera figure from the first good frame after it; < 0: mid-match
  // The viewer's camera samples (report.html): each robot's first frame at or after every multiple of
  // cameraSampleInterval s while it is not penalized (off the field it sees the side line), handed to cameraSample
  // as it is taken (none without one), so that the match keeps none.
  double cameraSampleInterval = 1.0;
  std::function<void(const CameraSnapshot& sample)> cameraSample;
  std::function<void(double simulated, double duration)> progress; // called now and then
};

struct MatchRobot
{
  int team = 1;
  int number = 1;
  RobotTrack track;
};

struct MatchResult
{
  Scene scene; // as played (seed, duration, players applied)
  std::string scenario, robotConfig, location;
  std::uint32_t seed = 1;
  std::vector<MatchRobot> robots;
  std::vector<RefereeEvent> events;
  int score[2] = {0, 0};
  int ownGoals[2] = {0, 0};
  double simulatedTime = 0.0; // s
  double wallTime = 0.0;      // s
  double cpuTime = 0.0;       // s of CPU, all threads of the process (llvmpipe's too)
  int threads = 1;            // the robots' part of each frame ran on this many threads
  // s of wall time: renderTime and cycleTime are summed over the robots, each measured by the
  // thread that ran it (with several threads they add up to more than robotsTime, the wall time
  // of the robots' parts of the frames); physicsTime is physics and referee, on one thread.
  double renderTime = 0.0, cycleTime = 0.0, robotsTime = 0.0, physicsTime = 0.0;
  std::int64_t frames = 0;                    // robot cycles run
  std::vector<Cycle::ModuleTime> moduleTimes; // each module's wall time in its thread, summed over all robots' cycles
  std::array<TeamBudgetCount, 2> teamCommunication; // team 1, team 2: messages, budget, losses
  TeamNetworkParameters teamNetwork;                // as the setup gave it
  CameraSnapshot snapshot;
};

/** Plays a match; throws ConfigError / std::runtime_error for bad scenes, configs or options. */
MatchResult runMatch(const MatchSetup& setup);

/** Its disturbances from the referee's events for robot `index`. */
std::vector<Disturbance> disturbancesOf(const std::vector<RefereeEvent>& events, int index);
} // namespace tessera
