// A match set's shards (disjoint, together the set) and the checks of run.json.
#include "Evaluation/MatchSet.h"
#include "Framework/CommandLine.h"
#include "Framework/ConfigError.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>
#include <set>

using namespace tessera;

namespace
{
MatchSet twoScenariosFiveSeeds()
{
  MatchSet set;
  set.scenarios = {"Compass", "NoCompass"};
  set.compare = true;
  set.firstSeed = 7;
  set.matches = 5;
  return set;
}
} // namespace

TEST(MatchSet, MatchesAreScenarioByScenarioInSeedOrder)
{
  const std::vector<PlannedMatch> planned = plannedMatches(twoScenariosFiveSeeds());
  ASSERT_EQ(planned.size(), 10u);
  EXPECT_EQ(planned[0].scenario, "Compass");
  EXPECT_EQ(planned[0].seed, 7u);
  EXPECT_EQ(planned[4].seed, 11u);
  EXPECT_EQ(planned[5].scenario, "NoCompass");
  EXPECT_EQ(planned[5].seed, 7u);
  EXPECT_EQ(planned[9].folder, std::filesystem::path("NoCompass/match-11"));
  MatchSet one = twoScenariosFiveSeeds();
  one.scenarios = {"Compass"};
  one.compare = false;
  EXPECT_EQ(plannedMatches(one)[2].folder, std::filesystem::path("match-9"));
}

TEST(MatchSet, ShardsAreDisjointAndCoverTheSet)
{
  const std::vector<PlannedMatch> planned = plannedMatches(twoScenariosFiveSeeds());
  // Worked out by hand for 10 matches in 3 shards: indices 0,3,6,9 / 1,4,7 / 2,5,8.
  const std::vector<std::vector<std::size_t>> expected = {{0, 3, 6, 9}, {1, 4, 7}, {2, 5, 8}};
  std::multiset<std::size_t> all;
  for(int i = 0; i < 3; ++i)
  {
    const Shard shard = parseShard(std::to_string(i) + "/3");
    std::vector<std::size_t> mine;
    for(const PlannedMatch& m : planned)
      if(shard.has(m.index))
        mine.push_back(m.index);
    EXPECT_EQ(mine, expected[static_cast<std::size_t>(i)]);
    all.insert(mine.begin(), mine.end());
  }
  EXPECT_EQ(all.size(), planned.size());
  EXPECT_EQ(std::set<std::size_t>(all.begin(), all.end()).size(), planned.size());
  // More shards than matches: the extra ones are empty, the set is still covered once.
  std::size_t covered = 0;
  for(int i = 0; i < 16; ++i)
    for(const PlannedMatch& m : planned)
      covered += Shard{i, 16}.has(m.index) ? 1 : 0;
  EXPECT_EQ(covered, planned.size());
  EXPECT_EQ(Shard({2, 5}).folderName(), "shard-2-of-5");
}

TEST(MatchSet, ABadShardIsAnErrorNamingTheOption)
{
  for(const char* bad : {"3/3", "1", "-1/2", "a/b", "0/0", "1/2/3"})
    EXPECT_THROW(parseShard(bad), CommandLineError) << bad;
  try
  {
    parseShard("4/4");
  }
  catch(const CommandLineError& e)
  {
    EXPECT_STREQ(e.what(), "--shard wants I/N with 0 <= I < N (e.g. 0/4), not '4/4'");
  }
}

TEST(MatchSet, RunFilesRoundTripAndTellSetsApart)
{
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / ("tessera-matchset-" + std::to_string(std::random_device{}()));
  MatchSet set = twoScenariosFiveSeeds();
  set.changes = {{"SelfLocator", {{"useOrientationPDF", false}}}};
  set.parameters["Compass"] = {{"SelfLocator", {{"useOrientationPDF", false}}}};
  writeRunFile({set, Shard{1, 4}}, folder);
  const RunFile back = readRunFile(folder);
  EXPECT_EQ(setDifference(set, back.set), "");
  EXPECT_EQ(back.shard.index, 1);
  EXPECT_EQ(back.shard.count, 4);
  MatchSet other = set;
  other.duration = 20.f;
  EXPECT_THAT(setDifference(set, other), ::testing::HasSubstr("key 'duration'"));
  std::filesystem::remove_all(folder);
  EXPECT_THROW(readRunFile(folder), ConfigError);
}
