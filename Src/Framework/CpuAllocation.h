// How many CPUs this process may use: those in its affinity mask (taskset, cgroups' cpusets,
// Slurm's task binding), and no more than the scheduler allocated to the task
// (SLURM_CPUS_PER_TASK, set by sbatch/srun --cpus-per-task), since without task binding Slurm
// leaves the whole node in the mask. An app sizes its processes and threads to this.
#pragma once

#include <optional>
#include <string>

namespace tessera
{
/**
 * The CPUs of an `affinity` mask of that many CPUs under a scheduler that allocated
 * `slurmCpusPerTask` (the variable's text; none outside Slurm). At least 1. A variable that is
 * not a whole number of at least 1 is an error naming it.
 */
int allocatedCpus(int affinity, const std::optional<std::string>& slurmCpusPerTask);

/** The CPUs of this process's affinity mask (sched_getaffinity), at least 1. */
int affinityCpus();

/** allocatedCpus(affinityCpus(), $SLURM_CPUS_PER_TASK). */
int processCpus();
} // namespace tessera
