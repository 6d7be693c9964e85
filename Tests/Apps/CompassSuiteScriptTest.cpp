// Util/compassSuite.sh on a suite of one venue: compasseval runs with the location's wall and
// with the team's, and the table holds what their JSON says, with the standard error worked
// out here from the share and the frames; a bad option exits 2 naming it.
#include "AppRun.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#ifdef TESSERA_WITH_SIMULATOR
namespace
{
using tessera::apptest::readText;
using tessera::apptest::Result;

class CompassSuiteScript : public tessera::apptest::FolderTest
{
protected:
  Result script(const std::string& arguments) const
  {
    return runCommand("Util/compassSuite.sh --bin " TESSERA_BINARY_DIR "/bin " + arguments);
  }
};
} // namespace

TEST_F(CompassSuiteScript, TablesEachVenueWithTheLocationsWallAndTheTeams)
{
  const std::filesystem::path suite = folder / "suite.json", out = folder / "out";
  std::ofstream(suite) << R"({"name": "one", "scenes": [{"venue": "lab", "scene": ")" TESSERA_SOURCE_DIR
                          R"(/Scenes/Lab2012.json"}]})";
  const Result r = script("--poses 6 --suite " + suite.string() + " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("| lab | location | "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| lab | team | "), std::string::npos) << r.out;

  const nlohmann::json table = nlohmann::json::parse(readText(out / "table.json"));
  ASSERT_EQ(table.size(), 2u);
  for(const nlohmann::json& row : table)
  {
    const std::string wall = row.at("wall");
    SCOPED_TRACE(wall);
    EXPECT_EQ(row.at("venue"), "lab");
    const nlohmann::json run = nlohmann::json::parse(readText(out / "lab" / (wall + ".json")));
    // Lab2012's location has a circle on the backdrop; the team sets up a rectangle.
    EXPECT_EQ(run.at("wall").at("shape"), wall == "location" ? "circle" : "rectangle");
    EXPECT_EQ(run.at("poses"), 6);
    EXPECT_EQ(row.at("frames"), run.at("frames"));
    EXPECT_EQ(row.at("learnedTiles"), run.at("learnedTiles"));
    const double frames = run.at("frames").get<double>();
    ASSERT_GT(frames, 0.0);
    for(const char* share : {"withinTen", "withinTwenty", "mirrorRejected"})
    {
      const double p = run.at("truth").at(share).get<double>();
      EXPECT_EQ(row.at(share).get<double>(), p) << share;
      EXPECT_NEAR(row.at(std::string(share) + "Se").get<double>(), std::sqrt(p * (1.0 - p) / frames), 1e-12) << share;
    }
  }
  EXPECT_NE(table[0].at("wall"), table[1].at("wall"));
}

TEST_F(CompassSuiteScript, ABadOptionExitsTwoNamingIt)
{
  Result r = script("--poses 0");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--poses"), std::string::npos) << r.err;
  r = script("--team-wall " + (folder / "nowhere.json").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--team-wall"), std::string::npos) << r.err;
  r = script("--walls team");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("'--walls'"), std::string::npos) << r.err;
}
#endif
