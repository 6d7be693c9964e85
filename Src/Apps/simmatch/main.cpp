// simmatch: headless simulated matches with a referee, and the statistics of how well the
// robots keep their playing direction. Each match runs in a process of its own (a World,
// every robot's Cycle, a Renderer with its OSMesa context for each of its --threads), up to
// --jobs at a time; the parent shows the progress and writes the report over all matches.
// For sweeps (Make/sweep.sh): --set changes parameters, --shard plays a part of the matches,
// --merge reports over several parts, --resume keeps what a folder has done (ShardedRun.h).
#include "Evaluation/MatchPool.h"
#include "Evaluation/MatchSetReport.h"
#include "Evaluation/ShardedRun.h"
#include "Framework/App.h"
#include "Framework/Config.h"
#include "Framework/CpuAllocation.h"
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
    "                [--snapshot S] [--min-tiles N] [--ambiguity] [--check-finite] [--team-loss P] [--team-delay S]\n"
    "                [--empty-model T:N,...]\n"
    "                [--config DIR] [--robot R] [--location L]\n"
    "                [--set Module.key=value]... [--set-file FILE.json] [--shard I/N] [--resume] [--progress S]\n"
    "       simmatch --merge DIR... [--out DIR]\n"
    "Plays K matches of the scene (seeds N .. N+K-1) with each robot running the scenario's module\n"
    "graph, and writes report.json, report.md, timing.json and per match plots into DIR.\n"
    "  --scene      default Scenes/Lab2012.json\n"
    "  --scenario   Config/Scenarios/<NAME>; default Compass if it exists, else Default\n"
    "  --compare    runs each scenario on the same seeds; DIR/<scenario>/ and DIR/compare.{md,json}\n"
    "  --duration   simulated seconds from INITIAL to FINISHED (default: the scene's match.duration)\n"
    "  --seed       first seed (default 1); --matches K (default 1); --jobs J parallel processes (default: the\n"
    "               CPUs of the process's affinity, at most $SLURM_CPUS_PER_TASK)\n"
    "  --threads    threads a match renders and runs its robots on (default: CPUs / matches running at once,\n"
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
    "  --check-finite  each frame, every robot's blackboard is searched for NaN and infinite numbers; the first\n"
    "               ends the match with an error naming robot, frame, representation and field (the soak's check)\n"
    "  --team-loss  probability (0..1) that a teammate's copy of a team message is lost (default 0)\n"
    "  --team-delay s a team message takes to arrive (default 0.01; plus up to 0.02 s of jitter)\n"
    "  --empty-model T:N,...  these robots (team T, number N) start without a learned background (their\n"
    "               BackgroundMatcher loads no model; the others load theirs: see --set BackgroundMatcher.modelFile)\n"
    "  --report-only  plays nothing: writes the reports again from DIR's match-*/match.json (same options)\n"
    "  --set        Module.key=value (repeatable; Module.group.key nests; value JSON or a bare word): a parameter\n"
    "               over what the module's file says, checked like a file; --set-file: {\"Module\": {...}}\n"
    "  --shard      I/N: plays the matches whose index (scenario, then seed) is I mod N, into DIR/shard-I-of-N\n"
    "  --resume     keeps the matches DIR already has done (same options; run.json says which), plays the rest\n"
    "  --merge      one report into --out over the matches in the run folders DIR... (e.g. shards), listing\n"
    "               the failed and missing ones; the folders must hold the same match set (run.json)\n"
    "  --progress   S: s between progress lines when stderr is no terminal (default 5)\n"
    "A progress bar (simulated time, real-time factor) is drawn when stderr is a terminal, else a line every S s.\n"
    "A failed match is named; the others still make the report (it lists the failed), and the exit status is 2.\n";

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
  bool checkFinite = false;
  bool reportOnly = false;
  double snapshot = -1.0;
  std::vector<std::string> settings, settingFiles; // --set, --set-file
  std::optional<Shard> shard;
  bool resume = false;
  double progressInterval = 5.0;
  int cpus = 1;
  std::filesystem::path configRoot = "Config";
  std::string robot = "Default", location;
  StatisticsParameters statistics;
  TeamNetworkParameters teamNetwork;
  std::vector<std::array<int, 2>> emptyModel;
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
  o.checkFinite = line.flag("--check-finite");
  o.reportOnly = line.flag("--report-only");
  o.snapshot = line.number("--snapshot", o.snapshot);
  o.statistics.minCompassTiles = line.count("--min-tiles", o.statistics.minCompassTiles, 1);
  o.teamNetwork.loss = line.number("--team-loss", o.teamNetwork.loss);
  o.teamNetwork.delay = line.number("--team-delay", o.teamNetwork.delay);
  try
  {
    o.teamNetwork.validate();
  }
  catch(const std::invalid_argument& e)
  {
    throw std::invalid_argument(std::string("--team-loss/--team-delay: ") + e.what());
  }
  if(const auto players = line.option("--empty-model"))
    for(const std::string& player : split(*players, ','))
    {
      const std::vector<std::string> parts = split(player, ':');
      if(parts.size() != 2)
        throw CommandLineError("--empty-model wants TEAM:NUMBER,... (e.g. 1:2), not '" + *players + "'");
      const int team = static_cast<int>(toNumber("--empty-model", parts[0]));
      const int number = static_cast<int>(toNumber("--empty-model", parts[1]));
      if(team < 1 || team > 2 || number < 1 || number > 20 || std::to_string(team) != parts[0] ||
         std::to_string(number) != parts[1])
        throw CommandLineError("--empty-model: team 1 or 2 and number 1..20, not '" + player + "'");
      o.emptyModel.push_back({team, number});
    }
  validateLoaded(o.statistics, "the command line");
  o.configRoot = line.value("--config", o.configRoot.string());
  o.robot = line.value("--robot", o.robot);
  o.location = line.value("--location", o.location);
  o.settings = line.all("--set");
  o.settingFiles = line.all("--set-file");
  if(const auto shard = line.option("--shard"))
    o.shard = parseShard(*shard);
  o.resume = line.flag("--resume");
  o.progressInterval = line.number("--progress", o.progressInterval);
  if(o.progressInterval < 0.0)
    throw std::invalid_argument("--progress: must be at least 0 s");
  line.positional(0, 0);
  if(o.scenarios.empty())
    o.scenarios = {std::filesystem::is_directory(o.configRoot / "Scenarios" / "Compass") ? "Compass" : "Default"};
  for(const std::string& s : o.scenarios)
    if(!std::filesystem::is_directory(o.configRoot / "Scenarios" / s))
      throw std::invalid_argument("scenario '" + s + "': no folder " + (o.configRoot / "Scenarios" / s).string());
  const int cores = processCpus();
  o.cpus = cores;
  if(o.jobs == 0)
    o.jobs = cores;
  // Matches at once times threads each stays within the cores.
  const int shards = o.shard ? o.shard->count : 1;
  const int ofShard = (o.matches * static_cast<int>(o.scenarios.size()) + shards - 1) / shards;
  const int atOnce = std::max(1, std::min(o.jobs, ofShard));
  if(o.threads == 0)
    o.threads = std::max(1, cores / atOnce);
  return o;
}
} // namespace

int simulate(CommandLine& line)
{
  if(line.flag("--merge"))
  {
    const std::filesystem::path out = line.value("--out", "Build/Reports/simmatch");
    const std::vector<std::string> runs = line.positional(1);
    mergeRuns(std::vector<std::filesystem::path>(runs.begin(), runs.end()), out, std::cout);
    return exitSuccess;
  }
  const Options o = parse(line.arguments());
  const Scene scene = loadScene(o.scene, {}, o.configRoot); // bad scenes fail here, before any process starts
  {
    Scene check = scene;
    if(o.duration)
      check.match.duration = *o.duration;
    validateLoaded(check.match, o.scene.string(), "match");
  }
  ParameterChanges changes;
  for(const std::string& file : o.settingFiles)
    addSettingsFile(changes, file);
  for(const std::string& setting : o.settings)
    addSetting(changes, setting);
  checkChanges(changes);

  MatchSet set;
  set.sceneFile = o.scene.string();
  set.sceneName = scene.name;
  set.scenarios = o.scenarios;
  set.compare = o.compare;
  set.duration = o.duration.value_or(scene.match.duration);
  set.players = o.players;
  for(int team = 1; team <= 2; ++team)
  {
    int n = 0;
    for(const SceneRobot& r : scene.robots)
      n += r.team == team ? 1 : 0;
    set.playersPerTeam = std::max(set.playersPerTeam, o.players > 0 ? std::min(n, o.players) : n);
  }
  set.ambiguity = o.ambiguity;
  set.teamNetwork = o.teamNetwork;
  set.emptyModel = o.emptyModel;
  set.firstSeed = o.seed;
  set.matches = o.matches;
  set.configRoot = o.configRoot.string();
  set.robot = o.robot;
  set.location = o.location.empty() ? scene.location : o.location;
  set.snapshot = o.snapshot;
  set.statistics = o.statistics;
  set.changes = toJson(changes);
  set.parameters = scenarioParameters(set, changes);
  set.revision = codeRevision();
  const RunFile runFile{set, o.shard.value_or(Shard())};
  const std::filesystem::path folder = o.shard ? o.out / o.shard->folderName() : o.out;
  if(o.resume)
    checkResumable(runFile, folder);
  std::filesystem::create_directories(folder);
  requireWritableFolder(folder); // before the matches, not after them
  writeRunFile(runFile, folder); // before any match, so that --merge knows the set of a run that died

  std::vector<PoolMatch> matches;
  std::size_t kept = 0;
  for(const PlannedMatch& planned : plannedMatches(set))
  {
    if(!runFile.shard.has(planned.index))
      continue;
    if(o.resume && matchDone(folder, planned))
    {
      ++kept;
      continue;
    }
    PoolMatch match;
    match.setup = matchSetup(set, planned);
    match.setup.threads = o.threads;
    match.setup.checkFinite = o.checkFinite;
    match.setup.parameterChanges = changes;
    match.directory = folder / planned.folder;
    match.log = o.log;
    match.mcap = o.mcap;
    matches.push_back(match);
  }
  if(o.resume)
    std::cerr << "simmatch: --resume keeps " << kept << " done matches, plays " << matches.size() << "\n";
  const PoolRun run =
      o.reportOnly || matches.empty() ? PoolRun() : playMatches(matches, o.jobs, set.duration, o.progressInterval);

  std::vector<CollectedMatch> collected;
  for(const CollectedMatch& c : collectMatches(set, {folder}))
    if(runFile.shard.has(c.match.index))
      collected.push_back(c);
  SetTiming timing;
  timing.jobs = std::min(o.jobs, static_cast<int>(std::max<std::size_t>(1, collected.size())));
  timing.threadsPerMatch = o.threads;
  timing.cores = o.cpus;
  timing.totalWallTime = run.wallTime;
  writeSetReports(set, collected, folder, timing, std::cout);
  return run.succeeded ? exitSuccess : exitError; // the failed matches are named above and in the report
}

int main(int argc, char** argv)
{
  return runApp(argc, argv, usage, simulate);
}
