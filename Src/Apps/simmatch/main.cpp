// simmatch: headless simulated matches with a referee, and the statistics of how well the
// robots keep their playing direction. Each match runs in a process of its own (a World,
// every robot's Cycle, a Renderer with its OSMesa context for each of its --threads), up to
// --jobs at a time; the parent draws a progress bar on a terminal and writes the report over
// all matches.
#include "Evaluation/MatchPool.h"
#include "Evaluation/ReportText.h"
#include "Framework/App.h"
#include "Framework/Config.h"
#include "Framework/FileAccess.h"
#include "Simulator/Scene.h"

#include <iostream>
#include <sstream>
#include <thread>

using namespace tessera;

namespace
{
const char* usage =
    "usage: simmatch [--scene SCENE.json] [--scenario NAME | --compare A,B,...] [--duration S] [--seed N]\n"
    "                [--matches K] [--jobs J] [--threads T] [--players N] [--out DIR] [--log] [--mcap]\n"
    "                [--snapshot S] [--min-tiles N] [--ambiguity]\n"
    "                [--config DIR] [--robot R] [--location L]\n"
    "Plays K matches of the scene (seeds N .. N+K-1) with each robot running the scenario's module\n"
    "graph, and writes report.json, report.md, timing.json and per match plots into DIR.\n"
    "  --scene      default Scenes/Lab2012.json\n"
    "  --scenario   Config/Scenarios/<NAME>; default Compass if it exists, else Default\n"
    "  --compare    runs each scenario on the same seeds; DIR/<scenario>/ and DIR/compare.{md,json}\n"
    "  --duration   simulated seconds from INITIAL to FINISHED (default: the scene's match.duration)\n"
    "  --seed       first seed (default 1); --matches K (default 1); --jobs J parallel processes (default: cores)\n"
    "  --threads    threads a match renders and runs its robots on (default: cores / matches running at once,\n"
    "               at least 1); the results do not depend on it\n"
    "  --players    robots a team (the scene's first N of each team; default all)\n"
    "  --location   Config/Locations/<L> for the robots (default: the one the scene names)\n"
    "  --out        default Build/Reports/simmatch\n"
    "  --log        a log per robot (logger.json's selection) in DIR/match-<seed>/logs\n"
    "  --mcap       the match as an MCAP timeline for Foxglove/Lichtblick in DIR/match-<seed>/match.mcap\n"
    "               (poses, ball, referee events, the field; with --log also the logged representations)\n"
    "  --snapshot   time (s) of the camera figure (default mid-match); --min-tiles N for the compass statistics\n"
    "  --ambiguity  ambiguity events (mirror kidnaps, restarts, turned get-ups; Simulator/Referee.h): the scene's\n"
    "               match.ambiguity if it is enabled there, else the default mix of Simulator/MatchRules.h\n"
    "               (per robot and minute of PLAYING 1 kidnap, 0.5 restarts, 1 turned get-up, 15 s apart)\n"
    "  --report-only  plays nothing: writes the reports again from DIR's match-*/match.json (same options)\n"
    "A progress bar (simulated time, real-time factor) is drawn when stderr is a terminal.\n";

struct Options
{
  std::filesystem::path scene = "Scenes/Lab2012.json";
  std::vector<std::string> scenarios;
  bool compare = false;
  std::optional<float> duration;
  std::uint32_t seed = 1;
  int matches = 1;
  int jobs = 0;
  int threads = 0;
  int players = 0;
  std::filesystem::path out = "Build/Reports/simmatch";
  bool log = false;
  bool mcap = false;
  bool ambiguity = false;
  bool reportOnly = false;
  double snapshot = -1.0;
  std::filesystem::path configRoot = "Config";
  std::string robot = "Default", location;
  StatisticsParameters statistics;
};

std::vector<std::string> split(const std::string& text, char separator)
{
  std::vector<std::string> parts;
  std::stringstream s(text);
  for(std::string part; std::getline(s, part, separator);)
    if(!part.empty())
      parts.push_back(part);
  return parts;
}

Options parse(std::vector<std::string> args)
{
  CommandLine line(std::move(args));
  Options o;
  o.scene = line.value("--scene", o.scene.string());
  if(const auto compared = line.option("--compare"))
  {
    o.scenarios = split(*compared, ',');
    o.compare = true;
    if(o.scenarios.size() < 2)
      throw std::invalid_argument("--compare: name at least two scenarios, e.g. Compass,NoCompass");
  }
  if(const auto scenario = line.option("--scenario"))
  {
    if(o.compare)
      throw std::invalid_argument("--scenario and --compare: give one of them");
    o.scenarios = {*scenario};
  }
  if(const std::optional<std::string> text = line.option("--duration"))
  {
    // 0 is no duration (it once meant "the scene's", which plays 600 s unasked).
    const double duration = toNumber("--duration", *text);
    if(!(duration > 0.0))
      throw CommandLineError("--duration wants a number of seconds > 0, not '" + *text + "'");
    o.duration = static_cast<float>(duration);
  }
  o.seed = static_cast<std::uint32_t>(line.count("--seed", static_cast<int>(o.seed), 0));
  o.matches = line.count("--matches", o.matches, 1);
  o.jobs = line.count("--jobs", 0, 1);
  o.threads = line.count("--threads", 0, 1);
  o.players = line.count("--players", 0, 1);
  o.out = line.value("--out", o.out.string());
  o.log = line.flag("--log");
  o.mcap = line.flag("--mcap");
  o.ambiguity = line.flag("--ambiguity");
  o.reportOnly = line.flag("--report-only");
  o.snapshot = line.number("--snapshot", o.snapshot);
  o.statistics.minCompassTiles = line.count("--min-tiles", o.statistics.minCompassTiles, 1);
  validateLoaded(o.statistics, "the command line");
  o.configRoot = line.value("--config", o.configRoot.string());
  o.robot = line.value("--robot", o.robot);
  o.location = line.value("--location", o.location);
  line.positional(0, 0);
  if(o.scenarios.empty())
    o.scenarios = {std::filesystem::is_directory(o.configRoot / "Scenarios" / "Compass") ? "Compass" : "Default"};
  for(const std::string& s : o.scenarios)
    if(!std::filesystem::is_directory(o.configRoot / "Scenarios" / s))
      throw std::invalid_argument("scenario '" + s + "': no folder " + (o.configRoot / "Scenarios" / s).string());
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if(o.jobs == 0)
    o.jobs = cores;
  // Matches at once times threads each stays within the cores.
  const int atOnce = std::min(o.jobs, o.matches * static_cast<int>(o.scenarios.size()));
  if(o.threads == 0)
    o.threads = std::max(1, cores / atOnce);
  return o;
}
} // namespace

int simulate(CommandLine& line)
{
  const Options o = parse(line.arguments());
  const Scene scene = loadScene(o.scene, {}, o.configRoot); // bad scenes fail here, before any process starts
  {
    Scene check = scene;
    if(o.duration)
      check.match.duration = *o.duration;
    validateLoaded(check.match, o.scene.string(), "match");
  }
  const float duration = o.duration.value_or(scene.match.duration);
  int perTeam = 0;
  for(int team = 1; team <= 2; ++team)
  {
    int n = 0;
    for(const SceneRobot& r : scene.robots)
      n += r.team == team ? 1 : 0;
    perTeam = std::max(perTeam, o.players > 0 ? std::min(n, o.players) : n);
  }

  std::vector<PoolMatch> matches;
  for(const std::string& scenario : o.scenarios)
    for(int k = 0; k < o.matches; ++k)
    {
      PoolMatch match;
      MatchSetup& setup = match.setup;
      setup.scene = o.scene;
      setup.configRoot = o.configRoot;
      setup.robot = o.robot;
      setup.location = o.location;
      setup.scenario = scenario;
      setup.duration = o.duration;
      setup.ambiguity = o.ambiguity;
      setup.seed = o.seed + static_cast<std::uint32_t>(k);
      setup.playersPerTeam = o.players;
      setup.threads = o.threads;
      setup.statistics = o.statistics;
      setup.snapshotTime = o.snapshot;
      match.directory = (o.compare ? o.out / scenario : o.out) / ("match-" + std::to_string(setup.seed));
      if(o.log)
        setup.logDirectory = match.directory / "logs";
      match.mcap = o.mcap;
      matches.push_back(match);
    }
  std::filesystem::create_directories(o.out);
  requireWritableFolder(o.out); // before the matches, not after them
  const PoolRun run = o.reportOnly ? PoolRun() : playMatches(matches, o.jobs, duration);
  if(!run.succeeded)
    return exitError; // the failed matches are named above

  std::vector<Report> reports;
  for(const std::string& scenario : o.scenarios)
  {
    ReportHeader header;
    header.scene = scene.name;
    header.sceneFile = o.scene.string();
    header.scenario = scenario;
    header.robot = o.robot;
    header.duration = duration;
    header.playersPerTeam = perTeam;
    ReportTiming timing;
    timing.jobs = std::min(o.jobs, static_cast<int>(matches.size()));
    timing.threadsPerMatch = o.threads;
    timing.cores = static_cast<int>(std::thread::hardware_concurrency());
    timing.totalWallTime = run.wallTime;
    std::vector<std::filesystem::path> folders;
    for(const PoolMatch& match : matches)
      if(match.setup.scenario == scenario)
        folders.push_back(match.directory);
    const ScenarioReport report = readReport(header, folders, timing, o.statistics);
    const std::filesystem::path folder = o.compare ? o.out / scenario : o.out;
    writeReport(report, folder);
    std::cout << runSummary(report) << "report: " << (folder / "report.md").string() << "\n\n";
    reports.push_back(report.report);
  }
  if(o.compare)
  {
    writeComparison(makeComparison(o.scenarios, reports), o.out);
    std::cout << "comparison: " << (o.out / "compare.md").string() << "\n";
  }
  return exitSuccess;
}

int main(int argc, char** argv)
{
  return runApp(argc, argv, usage, simulate);
}
