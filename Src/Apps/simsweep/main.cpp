// simsweep: a parameter sweep of simulated matches (Evaluation/Sweep.h), in three steps that a
// local loop or a Slurm job array runs (Make/sweep.sh): plan the points and tasks, play a task
// (one simmatch --shard), merge every point's shards and tabulate the results.
#include "Evaluation/Sweep.h"
#include "Evaluation/SweepTable.h"
#include "Framework/App.h"
#include "Framework/AtomicFile.h"
#include "Framework/Config.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <iostream>

using namespace tessera;

namespace
{
const char* usage =
    "usage: simsweep plan SWEEP.json [--out DIR]\n"
    "       simsweep task DIR I\n"
    "       simsweep merge DIR\n"
    "A sweep of simulated matches over a grid of parameters (format: README, 'Parameter sweeps').\n"
    "  plan   checks SWEEP.json and every setting in it, writes DIR/plan.json (the points: a setting on a scene,\n"
    "         each in DIR/points/<k>; the tasks: a block of a point's matches each) and the Slurm scripts\n"
    "         DIR/slurm/tasks.sbatch (a job array, a task a block) and DIR/slurm/merge.sbatch; prints 'tasks N'.\n"
    "         Default DIR: Build/Sweeps/<name>\n"
    "  task   plays task I (0-based, e.g. $SLURM_ARRAY_TASK_ID): simmatch --shard ... --resume into its point\n"
    "  merge  simmatch --merge of each point's shards, then DIR/sweep.md and DIR/sweep.json: the metric per\n"
    "         setting and scene with its spread, and the best setting\n"
    "Run from the repository root (the scenes and Config/ are found from there).\n";

std::filesystem::path sibling(const std::string& program)
{
  return std::filesystem::read_symlink("/proc/self/exe").parent_path() / program;
}

/** Runs simmatch with `arguments`, waits for it and returns its exit status. */
int runSimmatch(const std::vector<std::string>& arguments)
{
  const std::string program = sibling("simmatch").string();
  std::vector<char*> argv = {const_cast<char*>(program.c_str())};
  for(const std::string& a : arguments)
    argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::cout.flush();
  const pid_t pid = fork();
  if(pid < 0)
    throw std::runtime_error("cannot fork for simmatch");
  if(pid == 0)
  {
    execv(program.c_str(), argv.data());
    std::cerr << "simsweep: cannot run " << program << "\n";
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

/** The job array (a task a block of matches) and the merge job, for sbatch. */
void writeSlurmScripts(const SweepPlan& plan)
{
  const std::filesystem::path out = std::filesystem::absolute(plan.out), here = std::filesystem::current_path();
  std::string extra;
  for(const std::string& option : plan.sweep.sbatch)
    extra += "#SBATCH " + option + "\n";
  writeFileAtomically(out / "slurm" / "tasks.sbatch",
                      "#!/bin/bash\n#SBATCH --job-name=" + plan.sweep.name + "\n#SBATCH --array=0-" +
                          std::to_string(plan.tasks.size() - 1) +
                          "\n#SBATCH --cpus-per-task=" + std::to_string(plan.sweep.cpusPerTask) +
                          "\n#SBATCH --output=" + (out / "slurm" / "task-%a.out").string() +
                          "\n#SBATCH --chdir=" + here.string() + "\n" + extra + "exec " + sibling("simsweep").string() +
                          " task " + out.string() + " \"$SLURM_ARRAY_TASK_ID\"\n");
  writeFileAtomically(out / "slurm" / "merge.sbatch",
                      "#!/bin/bash\n#SBATCH --job-name=" + plan.sweep.name +
                          "-merge\n#SBATCH --cpus-per-task=1\n#SBATCH --output=" +
                          (out / "slurm" / "merge.out").string() + "\n#SBATCH --chdir=" + here.string() + "\n" + extra +
                          "exec " + sibling("simsweep").string() + " merge " + out.string() + "\n");
}

int merge(const SweepPlan& plan)
{
  for(const SweepPoint& point : plan.points)
  {
    std::vector<std::string> arguments = {"--merge"};
    if(std::filesystem::is_directory(point.folder))
      for(const auto& entry : std::filesystem::directory_iterator(point.folder))
        if(entry.is_directory() && entry.path().filename().string().rfind("shard-", 0) == 0 &&
           std::filesystem::exists(entry.path() / "run.json"))
          arguments.push_back(entry.path().string());
    if(arguments.size() == 1)
    {
      std::cerr << "simsweep: point " << point.index << " (" << point.folder.string() << "): no shard has run\n";
      continue;
    }
    std::sort(arguments.begin() + 1, arguments.end());
    arguments.insert(arguments.end(), {"--out", point.folder.string()});
    if(const int status = runSimmatch(arguments); status != 0)
      std::cerr << "simsweep: merging point " << point.index << " failed (simmatch exit " << status << ")\n";
  }
  const SweepTable table = sweepTable(plan);
  const std::string md = sweepMarkdown(table, plan.sweep.name);
  writeFileAtomically(plan.out / "sweep.md", md);
  writeFileAtomically(plan.out / "sweep.json", toJson(table).dump(2) + "\n");
  std::cout << md << "table: " << (plan.out / "sweep.md").string() << "\n";
  return exitSuccess;
}

int sweep(CommandLine& line)
{
  std::optional<std::string> out = line.option("--out");
  const std::vector<std::string> args = line.positional(2, 3);
  const std::string& command = args[0];
  if(command == "plan")
  {
    if(args.size() != 2)
      throw CommandLineError("plan wants one SWEEP.json");
    const SweepDescription description = readSweep(args[1]);
    const SweepPlan plan = planSweep(description, out ? *out : "Build/Sweeps/" + description.name);
    writePlan(plan);
    writeSlurmScripts(plan);
    std::cout << "tasks " << plan.tasks.size() << "\npoints " << plan.points.size() << "\nplan "
              << (plan.out / "plan.json").string() << "\n";
    return exitSuccess;
  }
  if(command == "task")
  {
    if(args.size() != 3)
      throw CommandLineError("task wants DIR and I");
    const SweepPlan plan = readPlan(args[1]);
    const int status = runSimmatch(taskArguments(plan, toCount("I", args[2], 0)));
    return status == 0 ? exitSuccess : exitError;
  }
  if(command == "merge")
  {
    if(args.size() != 2)
      throw CommandLineError("merge wants DIR");
    return merge(readPlan(args[1]));
  }
  throw CommandLineError("unknown command '" + command + "' (plan, task or merge)");
}
} // namespace

int main(int argc, char** argv)
{
  return runApp(argc, argv, usage, sweep);
}
