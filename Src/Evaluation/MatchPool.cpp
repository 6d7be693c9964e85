#include "Evaluation/MatchPool.h"

#include "Evaluation/MatchMcap.h"
#include "Evaluation/MatchPlots.h"
#include "Evaluation/MatchReport.h"
#include "Evaluation/ViewerData.h"

#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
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

namespace tessera
{
namespace
{
using Clock = std::chrono::steady_clock;

/** What a match process tells its parent while it runs (shared memory). */
struct Progress
{
  std::atomic<double> simulated{0.0};
  std::atomic<double> duration{1.0};
  std::atomic<int> state{0}; // 0 waiting, 1 running, 2 done, 3 failed
};

/** The pool's Progress, one a match, in memory the match processes share with it. */
class SharedProgress
{
public:
  explicit SharedProgress(std::size_t count) : count_(count)
  {
    void* memory = mmap(nullptr, sizeof(Progress) * count, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    if(memory == MAP_FAILED)
      throw std::runtime_error("cannot map shared memory for the progress of the matches");
    progress_ = static_cast<Progress*>(memory);
    for(std::size_t i = 0; i < count; ++i)
      new(&progress_[i]) Progress();
  }
  ~SharedProgress() { munmap(progress_, sizeof(Progress) * count_); }
  SharedProgress(const SharedProgress&) = delete;
  SharedProgress& operator=(const SharedProgress&) = delete;

  Progress& operator[](std::size_t i) { return progress_[i]; }

private:
  std::size_t count_;
  Progress* progress_;
};

// The camera samples as the match takes them, a line each, until viewer.json is written.
constexpr const char* cameraSpoolFile = "camera-samples.jsonl";

/** Runs in the match process: the match, its files, exit status 0 or 1. */
[[noreturn]] void playMatch(const PoolMatch& match, Progress& progress)
{
  int status = 0;
  std::filesystem::path partial = match.directory;
  partial += ".partial";
  try
  {
    std::filesystem::remove_all(partial);
    MatchSetup setup = match.setup;
    if(match.log)
      setup.logDirectory = partial / "logs";
    setup.progress = [&](double simulated, double duration)
    {
      progress.duration = duration;
      progress.simulated = simulated;
    };
    std::filesystem::create_directories(partial);
    CameraSamples cameraSamples(partial / cameraSpoolFile);
    setup.cameraSample = cameraSamples.recorder();
    progress.state = 1;
    const MatchResult result = runMatch(setup);
    writeJsonFile(partial / "match.json", matchOutcome(result, setup.statistics));
    writeJsonFile(partial / "timing.json", matchTiming(result));
    writeMatchPlots(result, setup.statistics, partial);
    if(match.mcap)
      writeMatchMcap(result, setup.statistics, partial / "match.mcap", setup.logDirectory);
    writeViewerData(partial / "viewer.json", result, setup.statistics, cameraSamples);
    std::filesystem::remove(cameraSamples.spool());
    std::filesystem::remove_all(match.directory);
    std::filesystem::rename(partial, match.directory);
    progress.state = 2;
  }
  catch(const std::exception& e)
  {
    // The failed match's folder holds only error.txt (and its logs, if any), so that nothing takes it for done.
    std::error_code ignored;
    std::filesystem::create_directories(partial, ignored);
    for(const char* file : {"match.json", "timing.json", "viewer.json", cameraSpoolFile})
      std::filesystem::remove(partial / file, ignored);
    std::ofstream(partial / "error.txt") << e.what() << "\n";
    std::filesystem::remove_all(match.directory, ignored);
    std::filesystem::rename(partial, match.directory, ignored);
    progress.state = 3;
    status = 1;
  }
  std::fflush(nullptr);
  _exit(status); // no static destructors of the parent's copy
}

std::string bar(double fraction, int width)
{
  const int filled = static_cast<int>(std::lround(std::clamp(fraction, 0.0, 1.0) * width));
  return "[" + std::string(static_cast<std::size_t>(filled), '#') +
         std::string(static_cast<std::size_t>(width - filled), '.') + "]";
}

std::string readFile(const std::filesystem::path& file)
{
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/** The progress: simulated time of all matches, matches done, real-time factors; as a bar for a terminal, else a
 * plain line. */
std::string progressLine(SharedProgress& progress, const std::vector<Clock::time_point>& started, std::size_t done,
                         double duration, Clock::time_point start, bool terminal)
{
  const auto now = Clock::now();
  double simulated = 0.0, total = 0.0, rtf = 0.0;
  int counted = 0;
  for(std::size_t i = 0; i < started.size(); ++i)
  {
    const double d = progress[i].duration, s = progress[i].state >= 2 ? d : progress[i].simulated.load();
    total += progress[i].state == 0 ? duration : d;
    simulated += s;
    if(progress[i].state == 1 && s > 0.0)
    {
      rtf += s / std::chrono::duration<double>(now - started[i]).count();
      ++counted;
    }
  }
  const double elapsed = std::chrono::duration<double>(now - start).count();
  std::ostringstream line;
  line << std::fixed << std::setprecision(1);
  if(terminal)
    line << "\r\033[K" << bar(total > 0.0 ? simulated / total : 0.0, 30) << " ";
  else
    line << "simmatch: " << elapsed << " s: ";
  line << simulated << " / " << total << " simulated s, " << done << "/" << started.size() << " matches done, "
       << std::setprecision(2) << (counted ? rtf / counted : 0.0) << "x real time each, "
       << (elapsed > 0.0 ? simulated / elapsed : 0.0) << "x in all" << (terminal ? "" : "\n");
  return line.str();
}
} // namespace

PoolRun playMatches(const std::vector<PoolMatch>& matches, int processes, double duration, double progressInterval)
{
  SharedProgress progress(matches.size());
  const bool terminal = isatty(STDERR_FILENO) == 1;
  const auto start = Clock::now();
  std::vector<Clock::time_point> started(matches.size());
  std::size_t next = 0, running = 0, done = 0;
  std::map<pid_t, std::size_t> byPid;
  PoolRun run;
  auto lastDraw = start - std::chrono::seconds(1), lastLine = start;
  while(done < matches.size())
  {
    while(running < static_cast<std::size_t>(processes) && next < matches.size())
    {
      std::cout.flush();
      std::cerr.flush();
      const pid_t pid = fork();
      if(pid < 0)
        throw std::runtime_error("cannot fork a process for a match");
      if(pid == 0)
        playMatch(matches[next], progress[next]);
      started[next] = Clock::now();
      byPid[pid] = next;
      ++next;
      ++running;
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if(pid > 0 && byPid.count(pid))
    {
      const PoolMatch& match = matches[byPid[pid]];
      --running;
      ++done;
      if(!WIFEXITED(status) || WEXITSTATUS(status) != 0)
      {
        run.succeeded = false;
        std::string message = readFile(match.directory / "error.txt");
        if(message.empty())
        {
          // It died without saying why (a signal, e.g. a crash or the scheduler): its folder says so instead.
          message = WIFSIGNALED(status) ? "killed by signal " + std::to_string(WTERMSIG(status)) + "\n" : "failed\n";
          std::filesystem::path partial = match.directory;
          partial += ".partial";
          std::error_code ignored;
          std::filesystem::remove_all(partial, ignored);
          std::filesystem::remove_all(match.directory, ignored);
          std::filesystem::create_directories(match.directory, ignored);
          std::ofstream(match.directory / "error.txt") << message;
        }
        std::cerr << (terminal ? "\r\033[K" : "") << "simmatch: " << match.setup.scenario << " seed "
                  << match.setup.seed << ": " << message;
      }
      continue;
    }
    if(terminal && Clock::now() - lastDraw >= std::chrono::milliseconds(250))
    {
      lastDraw = Clock::now();
      std::cerr << progressLine(progress, started, done, duration, start, true) << std::flush;
    }
    if(!terminal && std::chrono::duration<double>(Clock::now() - lastLine).count() >= progressInterval)
    {
      lastLine = Clock::now();
      std::cerr << progressLine(progress, started, done, duration, start, false) << std::flush;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  run.wallTime = std::chrono::duration<double>(Clock::now() - start).count();
  if(terminal)
    std::cerr << "\r\033[K";
  return run;
}
} // namespace tessera
