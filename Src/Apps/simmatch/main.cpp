// simmatch: headless simulated matches with a referee, and the statistics of how well the
// robots keep their playing direction. Each match runs in a process of its own (a World,
// every robot's Cycle, a Renderer with its OSMesa context for each of its --threads), up to
// --jobs at a time; the parent draws a progress bar on a terminal and writes the report over
// all matches.
#include "Framework/CommandLine.h"
#include "Framework/Config.h"
#include "Evaluation/MatchReport.h"
#include "Simulator/Scene.h"

#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <thread>

using namespace tessera;

namespace
{
const char* usage =
    "usage: simmatch [--scene SCENE.json] [--scenario NAME | --compare A,B,...] [--duration S] [--seed N]\n"
    "                [--matches K] [--jobs J] [--threads T] [--players N] [--out DIR] [--log] [--snapshot S]\n"
    "                [--min-tiles N]\n"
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
    "  --snapshot   time (s) of the camera figure (default mid-match); --min-tiles N for the compass statistics\n"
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
  if(const double duration = line.number("--duration", 0.0); duration != 0.0)
  {
    if(duration < 0.0)
      throw std::invalid_argument("--duration: must be positive");
    o.duration = static_cast<float>(duration);
  }
  o.seed = static_cast<std::uint32_t>(line.count("--seed", static_cast<int>(o.seed), 0));
  o.matches = line.count("--matches", o.matches, 1);
  o.jobs = line.count("--jobs", 0, 1);
  o.threads = line.count("--threads", 0, 1);
  o.players = line.count("--players", 0, 1);
  o.out = line.value("--out", o.out.string());
  o.log = line.flag("--log");
  o.reportOnly = line.flag("--report-only");
  o.snapshot = line.number("--snapshot", o.snapshot);
  o.statistics.minCompassTiles = line.count("--min-tiles", o.statistics.minCompassTiles, 1);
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

/** What a match process tells its parent while it runs (shared memory). */
struct Progress
{
  std::atomic<double> simulated{0.0};
  std::atomic<double> duration{1.0};
  std::atomic<int> state{0}; // 0 waiting, 1 running, 2 done, 3 failed
};

struct Job
{
  std::string scenario;
  std::uint32_t seed = 0;
  std::filesystem::path directory; // match-<seed>
  pid_t pid = -1;
  std::chrono::steady_clock::time_point started;
};

/** Runs in the child: one match, its files, exit status 0 or 1. */
[[noreturn]] void runChild(const Options& o, const Job& job, Progress& progress)
{
  int status = 0;
  try
  {
    MatchSetup setup;
    setup.scene = o.scene;
    setup.configRoot = o.configRoot;
    setup.robot = o.robot;
    setup.location = o.location;
    setup.scenario = job.scenario;
    setup.duration = o.duration;
    setup.seed = job.seed;
    setup.playersPerTeam = o.players;
    setup.threads = o.threads;
    setup.statistics = o.statistics;
    setup.snapshotTime = o.snapshot;
    if(o.log)
      setup.logDirectory = job.directory / "logs";
    setup.progress = [&](double simulated, double duration) {
      progress.duration = duration;
      progress.simulated = simulated;
    };
    progress.state = 1;
    const MatchResult result = runMatch(setup);
    std::filesystem::create_directories(job.directory);
    writeJsonFile(job.directory / "match.json", matchJson(result, o.statistics));
    writeJsonFile(job.directory / "timing.json", matchTiming(result));
    writeMatchPlots(result, o.statistics, job.directory);
    progress.state = 2;
  }
  catch(const std::exception& e)
  {
    std::error_code ignored;
    std::filesystem::create_directories(job.directory, ignored);
    std::ofstream(job.directory / "error.txt") << e.what() << "\n";
    progress.state = 3;
    status = 1;
  }
  std::fflush(nullptr);
  _exit(status); // no static destructors of the parent's copy
}

std::string bar(double fraction, int width)
{
  const int filled = static_cast<int>(std::lround(std::clamp(fraction, 0.0, 1.0) * width));
  return "[" + std::string(static_cast<std::size_t>(filled), '#') + std::string(static_cast<std::size_t>(width - filled), '.') + "]";
}

std::string readFile(const std::filesystem::path& file)
{
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
} // namespace

int main(int argc, char** argv)
{
  try
  {
    const std::vector<std::string> args(argv + 1, argv + argc);
    for(const std::string& a : args)
      if(a == "--help" || a == "-h")
      {
        std::cout << usage;
        return 0;
      }
    const Options o = parse(args);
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

    std::vector<Job> jobs;
    for(const std::string& scenario : o.scenarios)
      for(int k = 0; k < o.matches; ++k)
      {
        Job job;
        job.scenario = scenario;
        job.seed = o.seed + static_cast<std::uint32_t>(k);
        job.directory = (o.compare ? o.out / scenario : o.out) / ("match-" + std::to_string(job.seed));
        jobs.push_back(job);
      }
    std::filesystem::create_directories(o.out);

    auto* progress = static_cast<Progress*>(
        mmap(nullptr, sizeof(Progress) * jobs.size(), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0));
    if(progress == MAP_FAILED)
      throw std::runtime_error("simmatch: cannot map shared memory for the progress");
    for(std::size_t i = 0; i < jobs.size(); ++i)
      new(&progress[i]) Progress();

    const bool terminal = isatty(STDERR_FILENO) == 1;
    const auto start = std::chrono::steady_clock::now();
    std::size_t next = 0, running = 0, done = 0;
    std::map<pid_t, std::size_t> byPid;
    bool failed = false;
    auto lastDraw = start - std::chrono::seconds(1);
    if(o.reportOnly)
      done = jobs.size();
    while(done < jobs.size())
    {
      while(running < static_cast<std::size_t>(o.jobs) && next < jobs.size())
      {
        std::cout.flush();
        std::cerr.flush();
        const pid_t pid = fork();
        if(pid < 0)
          throw std::runtime_error("simmatch: fork failed");
        if(pid == 0)
          runChild(o, jobs[next], progress[next]);
        jobs[next].pid = pid;
        jobs[next].started = std::chrono::steady_clock::now();
        byPid[pid] = next;
        ++next;
        ++running;
      }
      int status = 0;
      const pid_t pid = waitpid(-1, &status, WNOHANG);
      if(pid > 0 && byPid.count(pid))
      {
        const std::size_t i = byPid[pid];
        --running;
        ++done;
        if(!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        {
          failed = true;
          std::string message = readFile(jobs[i].directory / "error.txt");
          if(message.empty())
            message = WIFSIGNALED(status) ? "killed by signal " + std::to_string(WTERMSIG(status)) + "\n" : "failed\n";
          std::cerr << (terminal ? "\r\033[K" : "") << "simmatch: " << jobs[i].scenario << " seed " << jobs[i].seed
                    << ": " << message;
        }
        continue;
      }
      const auto now = std::chrono::steady_clock::now();
      if(terminal && now - lastDraw >= std::chrono::milliseconds(250))
      {
        lastDraw = now;
        double simulated = 0.0, total = 0.0, rtf = 0.0;
        int counted = 0;
        for(std::size_t i = 0; i < jobs.size(); ++i)
        {
          const double d = progress[i].duration, s = progress[i].state >= 2 ? d : progress[i].simulated.load();
          total += progress[i].state == 0 ? duration : d;
          simulated += s;
          if(progress[i].state == 1 && s > 0.0)
          {
            rtf += s / std::chrono::duration<double>(now - jobs[i].started).count();
            ++counted;
          }
        }
        const double elapsed = std::chrono::duration<double>(now - start).count();
        std::ostringstream line;
        line << std::fixed << std::setprecision(1) << "\r\033[K" << bar(total > 0.0 ? simulated / total : 0.0, 30) << " "
             << simulated << " / " << total << " simulated s, " << done << "/" << jobs.size() << " matches done, "
             << std::setprecision(2) << (counted ? rtf / counted : 0.0) << "x real time each, "
             << (elapsed > 0.0 ? simulated / elapsed : 0.0) << "x in all";
        std::cerr << line.str() << std::flush;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    const double totalWall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if(terminal)
      std::cerr << "\r\033[K";
    munmap(progress, sizeof(Progress) * jobs.size());
    if(failed)
      return 1;

    std::vector<nlohmann::json> reports;
    for(const std::string& scenario : o.scenarios)
    {
      std::vector<nlohmann::json> matches;
      nlohmann::json timing = {{"matches", nlohmann::json::array()},
                               {"jobs", std::min<std::size_t>(static_cast<std::size_t>(o.jobs), jobs.size())},
                               {"threadsPerMatch", o.threads},
                               {"cores", std::thread::hardware_concurrency()},
                               {"totalWallTime", totalWall}};
      std::vector<std::uint32_t> seeds;
      for(const Job& job : jobs)
        if(job.scenario == scenario)
        {
          matches.push_back(readJsonFile(job.directory / "match.json"));
          timing["matches"].push_back(readJsonFile(job.directory / "timing.json"));
          seeds.push_back(job.seed);
        }
      const double rtf = meanRealTimeFactor(timing);
      timing["meanRealTimeFactor"] = rtf;
      const nlohmann::json header = {{"report", "simmatch"},
                                     {"scene", scene.name},
                                     {"sceneFile", o.scene.string()},
                                     {"scenario", scenario},
                                     {"robot", o.robot},
                                     {"location", matches.front().value("location", std::string())},
                                     {"duration", duration},
                                     {"playersPerTeam", perTeam},
                                     {"seeds", seeds}};
      const nlohmann::json report = reportJson(header, matches, o.statistics);
      const std::filesystem::path folder = o.compare ? o.out / scenario : o.out;
      writeJsonFile(folder / "report.json", report);
      writeJsonFile(folder / "timing.json", timing);
      writeTextFile(folder / "report.md", reportMarkdown(report, timing));
      std::cout << "simmatch: " << scene.name << ", scenario " << scenario << ", " << matches.size() << " match"
                << (matches.size() == 1 ? "" : "es") << " of " << std::defaultfloat << std::setprecision(6) << duration
                << " s, " << perTeam << (perTeam == 1 ? " robot" : " robots") << " a team" << std::fixed
                << std::setprecision(2) << ", real-time factor " << rtf << "x\n"
                << summaryTable(report) << "report: " << (folder / "report.md").string() << "\n\n";
      reports.push_back(report);
    }
    if(o.compare)
    {
      const nlohmann::json comparison = comparisonJson(o.scenarios, reports);
      writeJsonFile(o.out / "compare.json", comparison);
      writeTextFile(o.out / "compare.md", comparisonMarkdown(comparison));
      std::cout << "comparison: " << (o.out / "compare.md").string() << "\n";
    }
    return 0;
  }
  catch(const std::exception& e)
  {
    std::cerr << "simmatch: " << e.what() << "\n";
    return 1;
  }
}
