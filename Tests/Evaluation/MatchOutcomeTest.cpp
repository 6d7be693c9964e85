// A match file read back is the outcome that was written, NaN ("no data", null in JSON) included.
#include "Evaluation/MatchReport.h"

#include <gtest/gtest.h>

#include <cmath>

namespace tessera
{
TEST(MatchOutcome, ReadBackAsWrittenWithNaNForNull)
{
  MatchOutcome o;
  o.seed = 7;
  o.location = "Lab2012";
  o.score = {1, 0};
  o.teams.resize(2);
  o.teams[0].goals = 1;
  o.teams[0].statistics.correctShare = 0.75; // the others have no data: NaN
  o.robots.push_back({1, 2, 1, o.teams[0].statistics});
  o.events.push_back({RefereeEventType::goal, 12.5, 12.5, 0, 1, 2, RefereeDetail::goal, 1, 11.0, true});
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "tessera-match-outcome.json";
  writeJsonFile(file, o);
  const MatchOutcome read = readMatchOutcome(file);
  std::filesystem::remove(file);
  EXPECT_EQ(nlohmann::json(read).dump(), nlohmann::json(o).dump());
  EXPECT_EQ(read.teams[0].statistics.correctShare, 0.75);
  EXPECT_TRUE(std::isnan(read.teams[0].statistics.flippedShare));
  EXPECT_TRUE(std::isnan(read.all.statistics.positionError.median));
  EXPECT_EQ(read.events.at(0).credited, 1);
  EXPECT_TRUE(read.events.at(0).kicked);
}
} // namespace tessera
