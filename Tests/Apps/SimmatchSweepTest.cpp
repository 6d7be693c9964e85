// simmatch ready for sweeps, on the built executable: --set errors, shards merged into the
// unsharded report, --resume, a failed match among others, and the CPUs from affinity and Slurm.
#include "AppRun.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <thread>

#ifdef TESSERA_WITH_SIMULATOR
namespace
{
using tessera::apptest::readText;
using tessera::apptest::Result;

const std::filesystem::path simmatch = TESSERA_BINARY_DIR "/bin/simmatch";
// Short matches of one robot a team: enough to have outcomes, quick to play.
const std::string shortMatches = " --duration 2 --players 1 --scenario Compass";

nlohmann::json readJson(const std::filesystem::path& file)
{
  return nlohmann::json::parse(readText(file));
}

class SimmatchSweep : public tessera::apptest::FolderTest
{
protected:
  /** `prefix simmatch arguments` in the source folder. */
  Result run(const std::string& arguments, const std::string& prefix = "") const
  {
    return runCommand(prefix + " " + simmatch.string() + " " + arguments);
  }
};
} // namespace

TEST_F(SimmatchSweep, SetErrorsNameWhatIsWrongBeforeAnyMatch)
{
  const std::string out = " --out " + (folder / "x").string();
  const Result module = run("--set SelfLocatr.particles=10" + out);
  EXPECT_EQ(module.status, 2);
  EXPECT_EQ(module.err,
            "simmatch: --set SelfLocatr.particles=10: unknown module 'SelfLocatr' (did you mean 'SelfLocator'?)\n");
  const Result key = run("--set SelfLocator.particels=10" + out);
  EXPECT_EQ(key.status, 2);
  EXPECT_EQ(key.err, "simmatch: --set SelfLocator.particels=10: unknown key 'particels' (did you mean 'particles'?)\n");
  const Result kind = run("--set SelfLocator.particles=many" + out);
  EXPECT_EQ(kind.status, 2);
  EXPECT_EQ(kind.err, "simmatch: --set SelfLocator.particles=many: key 'particles' must be an integer, not a string\n");
  const Result absent = run("--set OraclePerceptProvider.postMissRate=0.5 --scenario Compass" + out);
  EXPECT_EQ(absent.status, 2);
  EXPECT_NE(absent.err.find("does not run"), std::string::npos) << absent.err;
  const std::filesystem::path file = folder / "set.json";
  std::ofstream(file) << "{\"SelfLocator\": {\"particles\": 1.5}}";
  const Result fromFile = run("--set-file " + file.string() + out);
  EXPECT_EQ(fromFile.status, 2);
  EXPECT_EQ(fromFile.err, "simmatch: " + file.string() + ": key 'particles' must be an integer, not a number\n");
  EXPECT_FALSE(std::filesystem::exists(folder / "x" / "match-1")) << "no match may start";
}

TEST_F(SimmatchSweep, MergedShardsGiveTheUnshardedReport)
{
  const std::string set = shortMatches + " --matches 3 --set SelfLocator.particles=150";
  ASSERT_EQ(run(set + " --out " + (folder / "whole").string()).status, 0);
  const std::string shards = (folder / "shards").string();
  ASSERT_EQ(run(set + " --shard 0/2 --out " + shards).status, 0);
  ASSERT_EQ(run(set + " --shard 1/2 --out " + shards).status, 0);
  // Disjoint: seeds 1 and 3 in shard 0, seed 2 in shard 1.
  EXPECT_EQ(readJson(folder / "shards/shard-0-of-2/report.json")["seeds"], nlohmann::json({1, 3}));
  EXPECT_EQ(readJson(folder / "shards/shard-1-of-2/report.json")["seeds"], nlohmann::json({2}));
  const Result merged =
      run("--merge " + shards + "/shard-0-of-2 " + shards + "/shard-1-of-2 --out " + (folder / "merged").string());
  ASSERT_EQ(merged.status, 0) << merged.err;
  const std::string whole = readText(folder / "whole/report.json");
  EXPECT_EQ(readText(folder / "merged/report.json"), whole);
  const nlohmann::json report = nlohmann::json::parse(whole);
  EXPECT_EQ(report["parameters"]["SelfLocator"]["particles"], 150);
  EXPECT_FALSE(report["revision"].get<std::string>().empty());
  EXPECT_FALSE(report.contains("missingMatches"));
  // One shard alone: the report over its matches, the others listed as missing.
  ASSERT_EQ(run("--merge " + shards + "/shard-1-of-2 --out " + (folder / "half").string()).status, 0);
  const nlohmann::json half = readJson(folder / "half/report.json");
  EXPECT_EQ(half["seeds"], nlohmann::json({2}));
  EXPECT_EQ(half["missingMatches"], nlohmann::json::parse(R"([{"seed": 1, "error": ""}, {"seed": 3, "error": ""}])"));
  // Shards of another set are not merged.
  ASSERT_EQ(run(shortMatches + " --matches 3 --shard 0/2 --out " + (folder / "other").string()).status, 0);
  const Result mixed = run("--merge " + shards + "/shard-1-of-2 " + (folder / "other/shard-0-of-2").string() +
                           " --out " + (folder / "mixed").string());
  EXPECT_EQ(mixed.status, 2);
  EXPECT_NE(mixed.err.find("is of another match set"), std::string::npos) << mixed.err;
}

TEST_F(SimmatchSweep, ResumeKeepsTheFinishedMatches)
{
  const std::string out = (folder / "run").string();
  const std::string set = shortMatches + " --matches 2 --out " + out;
  ASSERT_EQ(run(set).status, 0);
  const auto written = std::filesystem::last_write_time(folder / "run/match-1/match.json");
  const std::string report = readText(folder / "run/report.json");
  const Result again = run(set + " --resume");
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_NE(again.err.find("keeps 2 done matches, plays 0"), std::string::npos) << again.err;
  EXPECT_EQ(std::filesystem::last_write_time(folder / "run/match-1/match.json"), written);
  EXPECT_EQ(readText(folder / "run/report.json"), report);
  std::filesystem::remove_all(folder / "run/match-2");
  const Result fill = run(set + " --resume");
  ASSERT_EQ(fill.status, 0) << fill.err;
  EXPECT_NE(fill.err.find("keeps 1 done matches, plays 1"), std::string::npos) << fill.err;
  EXPECT_EQ(readText(folder / "run/report.json"), report);
  // Another set in the same folder is refused.
  const Result other = run(shortMatches + " --matches 2 --seed 5 --out " + out + " --resume");
  EXPECT_EQ(other.status, 2);
  EXPECT_NE(other.err.find("another match set (key 'firstSeed'"), std::string::npos) << other.err;
}

TEST_F(SimmatchSweep, AFailedMatchIsListedAndTheOthersStillReport)
{
  // Two matches one after the other; the first one's process is killed while it plays.
  const std::filesystem::path out = folder / "run";
  const std::string command = "cd " TESSERA_SOURCE_DIR " && exec " + simmatch.string() +
                              " --duration 8 --players 1 --matches 2 --jobs 1 --out " + out.string() + " >" +
                              (folder / "stdout.txt").string() + " 2>" + (folder / "stderr.txt").string();
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if(pid == 0)
  {
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  pid_t child = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while(child == 0 && std::chrono::steady_clock::now() < deadline)
  {
    std::ifstream children("/proc/" + std::to_string(pid) + "/task/" + std::to_string(pid) + "/children");
    children >> child;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ASSERT_GT(child, 0) << "no match process started";
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  kill(child, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_NE(readText(folder / "stderr.txt").find("seed 1: killed by signal 9"), std::string::npos);
  const nlohmann::json report = readJson(out / "report.json");
  EXPECT_EQ(report["seeds"], nlohmann::json({2}));
  EXPECT_EQ(report["failedMatches"], nlohmann::json::parse(R"([{"seed": 1, "error": "killed by signal 9"}])"));
  EXPECT_EQ(readText(out / "match-1/error.txt"), "killed by signal 9\n");
  EXPECT_FALSE(std::filesystem::exists(out / "match-1.partial"));
  // --resume plays the failed one again.
  const Result resumed = run("--duration 8 --players 1 --matches 2 --jobs 1 --resume --out " + out.string());
  EXPECT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_EQ(readJson(out / "report.json")["seeds"], nlohmann::json({1, 2}));
}

TEST_F(SimmatchSweep, ProcessesAndThreadsFollowTheAffinityAndSlurm)
{
  const std::string set = shortMatches + " --matches 2 --out " + (folder / "run").string();
  ASSERT_EQ(run(set, "taskset -c 0").status, 0);
  nlohmann::json timing = readJson(folder / "run/timing.json");
  EXPECT_EQ(timing["cores"], 1);
  EXPECT_EQ(timing["jobs"], 1);
  EXPECT_EQ(timing["threadsPerMatch"], 1);
  const Result slurm = run(set, "SLURM_CPUS_PER_TASK=1");
  ASSERT_EQ(slurm.status, 0) << slurm.err;
  timing = readJson(folder / "run/timing.json");
  EXPECT_EQ(timing["cores"], 1);
  EXPECT_EQ(timing["jobs"], 1);
  const Result bad = run(set, "SLURM_CPUS_PER_TASK=lots");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("SLURM_CPUS_PER_TASK"), std::string::npos) << bad.err;
}

TEST_F(SimmatchSweep, WithoutATerminalProgressIsPlainLines)
{
  // --progress 0: a line each time the pool looks, the first before any match can have ended.
  const Result result = run("--duration 2 --players 1 --progress 0 --out " + (folder / "run").string());
  ASSERT_EQ(result.status, 0);
  EXPECT_NE(result.err.find("simmatch: "), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("simulated s, 0/1 matches done"), std::string::npos) << result.err;
  EXPECT_EQ(result.err.find('\033'), std::string::npos);
}
#endif
