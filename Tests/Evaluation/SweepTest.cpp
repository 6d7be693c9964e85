// Sweep files (strict, validated), their grid of points and tasks, and the results table's
// choice of the best setting, on numbers worked out by hand.
#include "Evaluation/Sweep.h"
#include "Evaluation/SweepTable.h"
#include "Framework/ConfigError.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <random>

using namespace tessera;
using ::testing::HasSubstr;

namespace
{
class Sweeps : public testing::Test
{
protected:
  void SetUp() override
  {
    folder = std::filesystem::temp_directory_path() / ("tessera-sweep-" + std::to_string(std::random_device{}()));
    std::filesystem::create_directories(folder);
  }
  void TearDown() override { std::filesystem::remove_all(folder); }

  std::filesystem::path write(const std::string& text) const
  {
    const std::filesystem::path file = folder / "sweep.json";
    std::ofstream(file) << text;
    return file;
  }
  std::string errorOf(const std::string& text) const
  {
    try
    {
      readSweep(write(text));
    }
    catch(const ConfigError& e)
    {
      return e.what();
    }
    return "";
  }
  std::filesystem::path folder;
};

Spread mean(int n, double m)
{
  Spread s;
  s.n = n;
  s.mean = m;
  s.sd = 0.0;
  return s;
}
} // namespace

TEST_F(Sweeps, BadSweepFilesNameTheFileAndKey)
{
  const std::string file = (folder / "sweep.json").string();
  EXPECT_EQ(errorOf(R"({"seed": 3})"), file + ": unknown key 'seed' (did you mean 'seeds'?)");
  EXPECT_EQ(errorOf(R"({"seeds": "3"})"), file + ": key 'seeds' must be an integer, not a string");
  EXPECT_EQ(errorOf(R"({"seeds": 0})"), file + ": key 'seeds' must be at least 1");
  EXPECT_EQ(errorOf(R"({"better": "more"})"), file + ": key 'better' must be \"higher\" or \"lower\"");
  EXPECT_THAT(errorOf(R"({"metric": "all.corectShare"})"), HasSubstr("did you mean 'all.correctShare'?"));
  EXPECT_EQ(errorOf(R"({"parameters": {"SelfLocator.particles": []}})"),
            file + ": key 'parameters.SelfLocator.particles' must be a non-empty array of values");
  EXPECT_THAT(errorOf("{\n  \"seeds\": 2,\n  \"duration\": \n}"), HasSubstr(file + ":4:"));
}

TEST_F(Sweeps, TheGridIsEveryCombinationOnEveryScene)
{
  const SweepDescription sweep = readSweep(write(R"({
    "parameters": {"SelfLocator.particles": [100, 200, 300], "SelfLocator.useOrientationPDF": [true, false]},
    "scenes": ["Scenes/Lab2012.json", "Scenes/Workshop2012.json"], "scenarios": ["Compass", "NoCompass"],
    "seeds": 3, "duration": 10, "matchesPerTask": 4})"));
  const SweepPlan plan = planSweep(sweep, folder / "out");
  // 3 × 2 settings × 2 scenes; 3 seeds × 2 scenarios = 6 matches a point in blocks of 4: 2 tasks a point.
  ASSERT_EQ(plan.points.size(), 12u);
  EXPECT_EQ(plan.tasks.size(), 24u);
  EXPECT_EQ(plan.points[0].setting.at("SelfLocator.particles"), 100);
  EXPECT_EQ(plan.points[0].setting.at("SelfLocator.useOrientationPDF"), true);
  EXPECT_EQ(plan.points[1].scene, "Scenes/Workshop2012.json");
  EXPECT_EQ(plan.points[2].setting.at("SelfLocator.useOrientationPDF"), false);
  EXPECT_EQ(plan.points[11].setting.at("SelfLocator.particles"), 300);
  const std::vector<std::string> a = taskArguments(plan, 23);
  EXPECT_THAT(a, ::testing::Contains("--compare"));
  EXPECT_THAT(a, ::testing::Contains("Compass,NoCompass"));
  EXPECT_THAT(a, ::testing::Contains("SelfLocator.particles=300"));
  EXPECT_THAT(a, ::testing::Contains("1/2"));
  EXPECT_THAT(a, ::testing::Contains((folder / "out" / "points" / "11").string()));
  EXPECT_THROW(taskArguments(plan, 24), std::invalid_argument);
  writePlan(plan);
  EXPECT_EQ(readPlan(folder / "out").points.size(), 12u);
}

TEST_F(Sweeps, ASettingIsCheckedBeforeAnythingRuns)
{
  SweepDescription sweep;
  sweep.parameters = {{"SelfLocator.particels", {100}}};
  try
  {
    planSweep(sweep, folder);
    FAIL() << "no error";
  }
  catch(const ConfigError& e)
  {
    EXPECT_THAT(e.what(), HasSubstr("--set SelfLocator.particels=100: unknown key 'particels' (did you mean "));
  }
}

TEST(SweepTable, TheBestSettingIsByThePooledMeanAndDisagreeingScenesAreNamed)
{
  SweepTable table;
  table.better = "higher";
  table.columns = {{"Lab", "Compass"}, {"Hall", "Compass"}};
  // Row 0: 0.9 (2) and 0.5 (2), pooled 0.7; row 1: 0.8 (2) and 0.7 (2), pooled 0.75. Row 1 is best, Lab disagrees.
  table.rows.resize(2);
  table.rows[0].cells = {mean(2, 0.9), mean(2, 0.5)};
  table.rows[0].pooled = mean(4, 0.7);
  table.rows[1].cells = {mean(2, 0.8), mean(2, 0.7)};
  table.rows[1].pooled = mean(4, 0.75);
  chooseBest(table);
  EXPECT_EQ(table.best, 1);
  EXPECT_EQ(table.disagrees, std::vector<std::string>{"Lab / Compass"});
  table.better = "lower";
  chooseBest(table);
  EXPECT_EQ(table.best, 0);
  EXPECT_EQ(table.disagrees, std::vector<std::string>{"Lab / Compass"}); // 0.8 < 0.9 there
  // A row without matches never wins.
  table.rows[0].pooled = Spread();
  chooseBest(table);
  EXPECT_EQ(table.best, 1);
}

TEST(SweepTable, TheTableSaysWhenTheBestIsTiedOrNotBestEverywhere)
{
  SweepTable table;
  table.metric = "all.correctShare";
  table.columns = {{"Lab", "Compass"}};
  table.rows.resize(2);
  table.rows[0].setting = {{"SelfLocator.particles", 100}};
  table.rows[1].setting = {{"SelfLocator.particles", 200}};
  for(SweepRow& row : table.rows)
  {
    row.cells = {mean(3, 1.0)};
    row.pooled = mean(3, 1.0);
  }
  chooseBest(table);
  const std::string md = sweepMarkdown(table, "tie");
  EXPECT_THAT(md, HasSubstr("| SelfLocator.particles = 100 **(best)** | 1 ± 0 (3) | 1 ± 0 (3) | 0 | 0 |"));
  EXPECT_THAT(md, HasSubstr("1 other setting(s) have the same mean"));
  EXPECT_EQ(toJson(table)["best"], nlohmann::json({{"SelfLocator.particles", 100}}));
}
