// The CPUs a process may use: its affinity mask, capped by Slurm's SLURM_CPUS_PER_TASK.
#include "Framework/CpuAllocation.h"
#include "Framework/CommandLine.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sched.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace tessera;

TEST(CpuAllocation, TheSchedulersAllocationCapsTheAffinity)
{
  EXPECT_EQ(allocatedCpus(8, std::nullopt), 8);
  EXPECT_EQ(allocatedCpus(8, "2"), 2);
  EXPECT_EQ(allocatedCpus(1, "4"), 1); // a mask of one CPU is one CPU, whatever the allocation says
  EXPECT_EQ(allocatedCpus(0, std::nullopt), 1);
}

TEST(CpuAllocation, ABadAllocationIsAnErrorNamingTheVariable)
{
  for(const char* bad : {"0", "two", "-1", ""})
  {
    std::string message;
    try
    {
      allocatedCpus(4, std::string(bad));
    }
    catch(const CommandLineError& e)
    {
      message = e.what();
    }
    EXPECT_THAT(message, ::testing::HasSubstr("environment variable SLURM_CPUS_PER_TASK")) << "'" << bad << "'";
  }
}

TEST(CpuAllocation, TheAffinityMaskIsCounted)
{
  // In a child, so that this process keeps its mask: bound to the first CPU it may use, it sees one.
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if(pid == 0)
  {
    cpu_set_t set;
    CPU_ZERO(&set);
    if(sched_getaffinity(0, sizeof(set), &set) != 0)
      _exit(10);
    int first = 0;
    while(!CPU_ISSET(first, &set))
      ++first;
    cpu_set_t one;
    CPU_ZERO(&one);
    CPU_SET(first, &one);
    if(sched_setaffinity(0, sizeof(one), &one) != 0)
      _exit(11);
    setenv("SLURM_CPUS_PER_TASK", "3", 1);
    _exit(affinityCpus() == 1 && processCpus() == 1 ? 0 : 12);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  cpu_set_t set;
  CPU_ZERO(&set);
  ASSERT_EQ(sched_getaffinity(0, sizeof(set), &set), 0);
  EXPECT_EQ(affinityCpus(), CPU_COUNT(&set));
}
