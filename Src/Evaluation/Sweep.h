// A parameter sweep of simulated matches (Make/sweep.sh, simsweep): a JSON file naming the grid
//   {
//     "name": "compass-weight",
//     "parameters": {"SelfLocator.useOrientationPDF": [true, false]},   // Module.key: values
//     "scenes": ["Scenes/Lab2012.json"], "scenarios": ["Default"],
//     "firstSeed": 1, "seeds": 4, "duration": 20, "players": 1, "ambiguity": false,
//     "metric": "all.correctShare", "better": "higher",
//     "matchesPerTask": 2, "cpusPerTask": 2, "sbatch": ["--partition=short"]
//   }
// Every combination of the parameters' values (a setting) is played on every scene: a point, one
// simmatch match set in <out>/points/<k>. A point's matches (scenarios × seeds) are split into
// blocks of matchesPerTask, one task (a simmatch --shard) each, so a Slurm job array has one
// task a block; simmatch --merge then makes each point's report, and the table (SweepTable.h)
// sets the points side by side.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace tessera
{
struct SweepDescription
{
  std::string name = "sweep";
  nlohmann::json parameters = nlohmann::json::object(); // "Module.key" -> [values]; their product is the grid
  std::vector<std::string> scenes = {"Scenes/Lab2012.json"};
  std::vector<std::string> scenarios = {"Compass"};
  std::uint32_t firstSeed = 1;
  int seeds = 4;         // matches a scene, scenario and setting
  float duration = 60.f; // simulated s a match
  int players = 0;       // robots a team (0: all of the scene's)
  bool ambiguity = false;
  std::string metric = "all.correctShare"; // <group>.<headline> of report.json's summary
  std::string better = "higher";           // or "lower": how the best setting is chosen
  int matchesPerTask = 4;                  // a Slurm task's block of matches
  int cpusPerTask = 2;                     // sbatch --cpus-per-task
  std::vector<std::string> sbatch;         // further sbatch options, as given

  /** Ranges and names; an error names the file and the key. */
  void validate(const std::string& origin) const;
};

/** Reads a sweep file strictly (unknown keys and wrong kinds are errors naming the file and key) and validates it. */
SweepDescription readSweep(const std::filesystem::path& file);

/** A scene and a setting of the parameters: one simmatch match set. */
struct SweepPoint
{
  int index = 0;
  std::map<std::string, nlohmann::json> setting; // "Module.key" -> value
  std::string scene;
  std::filesystem::path folder;       // <out>/points/<index>
  std::vector<std::string> arguments; // simmatch's, but for --shard and --out
};

/** A task: one shard of one point. */
struct SweepTask
{
  int point = 0;
  int shard = 0, shards = 1;
};

struct SweepPlan
{
  SweepDescription sweep;
  std::filesystem::path out;
  std::vector<SweepPoint> points; // settings in the order of the grid (the last parameter fastest), each scene
  std::vector<SweepTask> tasks;   // point by point
};

/** The points and tasks of `sweep` into `out`; every setting is checked like simmatch --set before anything runs. */
SweepPlan planSweep(const SweepDescription& sweep, const std::filesystem::path& out);

/** simmatch's arguments for task `task` of `plan`. */
std::vector<std::string> taskArguments(const SweepPlan& plan, int task);

/** plan.json in `out`, written atomically; read back strictly. */
void writePlan(const SweepPlan& plan);
SweepPlan readPlan(const std::filesystem::path& out);
} // namespace tessera
