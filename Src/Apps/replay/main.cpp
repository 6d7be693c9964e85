// replay: runs a recorded log through the module graph. The log provides what the
// platform provided, and what any module named with --feed provided; the other modules
// run again, with this build's code and this configuration's parameters.
#include "Framework/App.h"
#include "Platform/Log/Expectations.h"
#include "Platform/Log/LogReplay.h"
#include "Platform/Log/Logger.h"

#include <chrono>
#include <iostream>
#include <optional>
#include <sstream>

using namespace tessera;

namespace
{
const char* usage =
    "usage: replay LOG [options]\n"
    "  --feed NAME[,NAME]  the log also provides what module NAME (or representation NAME) provided\n"
    "  --first N --last M  replay frames N..M (0-based positions in the log)\n"
    "  --out FILE          record a new log (the representations logger.json names)\n"
    "  --print REP         print REP as JSON after each frame (repeatable)\n"
    "  --step              interactive: Enter = next frame, a number = seek there, q = quit\n"
    "  --expect FILE       compare each frame's outputs with stored expectations; exit 1 if they differ\n"
    "  --write-expect FILE --check REP[,REP] [--tolerance T]   store this run's outputs as expectations\n"
    "  --config DIR --robot R --location L --scenario S   which configuration to run\n"
    "                      (robot, location and scenario default to those the log was recorded with)\n";

std::vector<std::string> split(const std::string& list)
{
  std::vector<std::string> items;
  std::stringstream stream(list);
  for(std::string item; std::getline(stream, item, ',');)
    if(!item.empty())
      items.push_back(item);
  return items;
}

/**
 * The --step prompt: Enter plays the next frame, a number seeks there, q (or the end of the
 * input) quits. A typo is said and asked again, it does not end the replay. False: quit.
 */
bool prompt(LogReplay& replay)
{
  for(;;)
  {
    std::string line;
    if(!std::getline(std::cin, line) || line == "q")
      return false;
    if(line.empty())
      return true;
    try
    {
      replay.seek(static_cast<std::size_t>(toCount("a frame position", line)));
      return true;
    }
    catch(const std::exception& e)
    {
      std::cout << "replay: " << e.what() << " (Enter = next frame, a number = seek there, q = quit) > " << std::flush;
    }
  }
}

int replayLog(CommandLine& line)
{
  std::vector<std::string> feed;
  for(const std::string& list : line.all("--feed"))
    for(const std::string& name : split(list))
      feed.push_back(name);
  const std::vector<std::string> print = line.all("--print");
  const auto first = static_cast<std::size_t>(line.count("--first", 0));
  const int lastOption = line.count("--last", -1, 0); // -1: to the end
  const std::size_t last = lastOption < 0 ? static_cast<std::size_t>(-1) : static_cast<std::size_t>(lastOption);
  const std::string outFile = line.value("--out", "");
  const bool interactive = line.flag("--step");
  const std::string expectFile = line.value("--expect", "");
  const std::string writeExpectFile = line.value("--write-expect", "");
  const std::vector<std::string> checked = split(line.value("--check", ""));
  const double tolerance = line.number("--tolerance", 1e-4);
  // The robot, location and scenario the log was recorded with are the defaults; the
  // configuration options given here come after them and so win.
  std::vector<std::string> configArgs;
  for(const char* option : {"--config", "--robot", "--location", "--scenario"})
    if(const auto value = line.option(option))
      configArgs.insert(configArgs.end(), {option, *value});
  const std::string logFile = line.positional(1, 1).front();

  if(!outFile.empty())
    refuseToOverwrite(logFile, outFile);
  std::string note;
  const Config config = replayConfig(LogReader(logFile).header(), configArgs, &note);
  if(!note.empty())
    std::cerr << "replay: note: " << note << "\n";
  LogReplay replay(logFile, config, feed);
  for(const std::string& name : replay.unread())
    std::cerr << "replay: note: the log holds " << name << ", which no module of this configuration reads\n";
  if(!replay.log().damage().empty())
    std::cerr << "replay: warning: " << replay.log().damage() << "\n";
  std::unique_ptr<Logger> logger;
  if(!outFile.empty())
    logger = std::make_unique<Logger>(replay.cycle().config(), outFile,
                                      nlohmann::json{{"app", "replay"}, {"from", logFile}, {"feed", feed}});
  std::optional<ExpectationCheck> expected;
  if(!expectFile.empty())
    expected.emplace(expectFile);
  std::optional<Expectations> written;
  if(!writeExpectFile.empty())
  {
    if(checked.empty())
      throw CommandLineError("--write-expect needs --check REP[,REP]");
    written = Expectations(checked, tolerance, std::filesystem::path(logFile).filename().string());
  }
  replay.seek(std::min(first, replay.frameCount()));
  const auto start = std::chrono::steady_clock::now();
  std::size_t played = 0;
  while(replay.position() <= last && replay.step())
  {
    ++played;
    const LogFrame& frame = replay.currentFrame();
    if(logger)
      logger->record(replay.cycle().blackboard(), frame.frame);
    if(written)
      written->add(frame.frame, replay.cycle().blackboard());
    if(expected)
      expected->check(played - 1, frame.frame, replay.cycle().blackboard(), std::cout);
    for(const std::string& name : print)
      std::cout << "frame " << frame.frame << " " << name << " "
                << replay.cycle().blackboard().entry(name).toJson().dump() << "\n";
    if(interactive)
    {
      std::cout << "[" << replay.position() - 1 << "/" << replay.frameCount() << "] frame " << frame.frame << " > "
                << std::flush;
      if(!prompt(replay))
        break;
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "replayed " << played << " of " << replay.log().frameCount() << " frames of " << logFile << " in "
            << seconds << " s (" << (played ? 1000.0 * seconds / static_cast<double>(played) : 0.0)
            << " ms a frame); the log provided: ";
  for(const std::string& name : replay.fed())
    std::cout << name << " ";
  std::cout << "\n";
  if(logger)
    std::cout << "wrote " << logger->writer().framesWritten() << " frames to " << outFile << "\n";
  if(written)
  {
    written->save(writeExpectFile);
    std::cout << "wrote expectations of " << written->frameCount() << " frames to " << writeExpectFile << "\n";
  }
  if(expected)
    return expected->finish(played, std::cout) ? exitSuccess : exitOutputsDiffer;
  return exitSuccess;
}
} // namespace

int main(int argc, char** argv)
{
  return runApp(argc, argv, usage, replayLog);
}
