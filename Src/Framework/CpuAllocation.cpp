#include "Framework/CpuAllocation.h"

#include "Framework/CommandLine.h"

#include <sched.h>

#include <algorithm>
#include <cstdlib>
#include <thread>

namespace tessera
{
int allocatedCpus(int affinity, const std::optional<std::string>& slurmCpusPerTask)
{
  int cpus = std::max(1, affinity);
  if(slurmCpusPerTask)
    cpus = std::min(cpus, toCount("environment variable SLURM_CPUS_PER_TASK", *slurmCpusPerTask, 1));
  return cpus;
}

int affinityCpus()
{
  cpu_set_t set;
  CPU_ZERO(&set);
  if(sched_getaffinity(0, sizeof(set), &set) == 0)
    return std::max(1, CPU_COUNT(&set));
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

int processCpus()
{
  const char* slurm = std::getenv("SLURM_CPUS_PER_TASK");
  return allocatedCpus(affinityCpus(), slurm ? std::optional<std::string>(slurm) : std::nullopt);
}
} // namespace tessera
