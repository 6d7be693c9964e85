// The venue suite (Scenes/Suite.json) and its table: every scene loads with its panorama, the
// suite spans both rule sets and all three backdrop shapes, each venue's wall stands where its
// backdrop is (worked out from the scene's geometry, not read from the wall files' comments) or,
// in an off-centre room, is the wall a team sets up without measuring, and the suite has such
// rooms of several sizes with walls 4 to 20 m away; bad suite files name the file and key, and
// the table's figures on matches whose answers are known by construction.
#include "Evaluation/SuiteReport.h"
#include "Framework/Config.h"
#include "Modules/Configuration/BackgroundWallProvider/BackgroundWallProvider.h"
#include "Simulator/Scene.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <set>

namespace tessera
{
namespace
{
using ::testing::HasSubstr;

const std::filesystem::path suiteFile = TESSERA_SOURCE_DIR "/Scenes/Suite.json";
const std::filesystem::path configRoot = TESSERA_SOURCE_DIR "/Config";

struct TempFolder
{
  TempFolder()
      : path(std::filesystem::temp_directory_path() / ("tessera-suite-" + std::to_string(std::random_device{}())))
  {
    std::filesystem::create_directories(path);
  }
  ~TempFolder() { std::filesystem::remove_all(path); }
  std::filesystem::path write(const std::string& name, const std::string& text) const
  {
    std::filesystem::create_directories((path / name).parent_path());
    std::ofstream(path / name) << text;
    return path / name;
  }
  std::filesystem::path path;
};

std::string errorOf(const std::function<void()>& f)
{
  try
  {
    f();
  }
  catch(const std::exception& e)
  {
    return e.what();
  }
  return "no error";
}
} // namespace

TEST(VenueSuite, SpansBothRuleSetsAndEveryBackdropShapeOnDifferentPanoramas)
{
  const VenueSuite suite = loadSuite(suiteFile);
  EXPECT_GE(suite.venues.size(), 8u);
  std::set<std::string> photos;
  std::set<GoalColour> goals;
  std::set<BackdropShape> shapes;
  for(const SuiteVenue& v : suite.venues)
  {
    SCOPED_TRACE(v.venue);
    const Scene scene = loadScene(v.sceneFile, {}, configRoot); // the photo must be in Assets/Backdrops
    // The row is named after the panorama; a panorama used again (an off-centre room) adds "-<what>".
    const bool again = !photos.insert(scene.backdrop.photo).second;
    if(again)
      EXPECT_EQ(v.venue.rfind(scene.backdrop.photo + "-", 0), 0u) << "panorama used twice: " << scene.backdrop.photo;
    else
      EXPECT_EQ(v.venue.substr(0, v.venue.find('-')), scene.backdrop.photo);
    shapes.insert(scene.backdrop.shape);
    goals.insert(scene.field.goalColour);
  }
  EXPECT_EQ(shapes.size(), 3u);
  EXPECT_EQ(goals, (std::set<GoalColour>{GoalColour::white, GoalColour::yellow}));
}

TEST(VenueSuite, EachVenuesWallStandsWhereItsBackdropIs)
{
  for(const SuiteVenue& v : loadSuite(suiteFile).venues)
  {
    SCOPED_TRACE(v.venue);
    const Scene scene = loadScene(v.sceneFile, {}, configRoot);
    BackgroundWallProviderParameters wall;
    Config::fromRoot(configRoot, {"Default", scene.location, "Default"}).loadInto("backgroundWallProvider", wall);
    if(scene.backdrop.shape == BackdropShape::box && !scene.backdrop.room.centre.isZero())
    {
      // An off-centre room: the wall is what a team sets up without measuring it.
      const nlohmann::json team = readJsonFile(configRoot / "Walls" / "teamRectangle.json");
      const auto teamWall = mergeStrict(nlohmann::json(BackgroundWallProviderParameters{}), team, "teamRectangle.json")
                                .get<BackgroundWallProviderParameters>();
      EXPECT_EQ(nlohmann::json(wall), nlohmann::json(teamWall));
    }
    else if(scene.backdrop.shape == BackdropShape::box)
    {
      // The rectangle lies on the room's walls: half the room less half the carpet, both ways.
      ASSERT_EQ(wall.shape, WallShape::rectangle);
      EXPECT_NEAR(wall.offset, scene.backdrop.room.size.x() / 2.f - scene.field.carpetHalfLength(), 1e-4f);
      EXPECT_NEAR(wall.offset, scene.backdrop.room.size.y() / 2.f - scene.field.carpetHalfWidth(), 1e-4f);
    }
    else
    {
      ASSERT_EQ(wall.shape, WallShape::circle);
      EXPECT_FLOAT_EQ(wall.radius, scene.backdrop.radius);
    }
  }
}

TEST(VenueSuite, HasOffCentreRoomsOfSeveralSizesWithWallsFourToTwentyMetresAway)
{
  std::set<GoalColour> goals;
  float nearest = 1e9f, farthest = 0.f;
  std::set<int> sizes; // the rooms' areas, m^2 rounded
  for(const SuiteVenue& v : loadSuite(suiteFile).venues)
  {
    const Scene scene = loadScene(v.sceneFile, {}, configRoot);
    const RoomWalls& room = scene.backdrop.room;
    if(scene.backdrop.shape != BackdropShape::box || room.centre.isZero())
      continue;
    SCOPED_TRACE(v.venue);
    // The walls' distances from the field centre, along x and y: they differ around the field.
    const float distances[4] = {room.high().x(), -room.low().x(), room.high().y(), -room.low().y()};
    EXPECT_GT(*std::max_element(distances, distances + 4) - *std::min_element(distances, distances + 4), 0.9f);
    EXPECT_NE(distances[0], distances[1]);
    EXPECT_NE(distances[2], distances[3]);
    nearest = std::min(nearest, *std::min_element(distances, distances + 4));
    farthest = std::max(farthest, *std::max_element(distances, distances + 4));
    sizes.insert(static_cast<int>(std::lround(room.size.prod())));
    goals.insert(scene.field.goalColour);
  }
  EXPECT_GE(sizes.size(), 3u);
  EXPECT_EQ(goals, (std::set<GoalColour>{GoalColour::white, GoalColour::yellow}));
  EXPECT_LE(nearest, 4.f);
  EXPECT_GE(farthest, 20.f);
}

TEST(VenueSuite, ABadSuiteNamesTheFileAndKey)
{
  TempFolder dir;
  dir.write("Lab.json", "{}");
  const auto message = [&](const std::string& text)
  {
    const std::filesystem::path file = dir.write("Suite.json", text);
    return errorOf([&] { loadSuite(file); });
  };
  EXPECT_THAT(message(R"({"name": "s", "scenes": [{"venue": "lab", "scene": "Gym.json"}]})"),
              ::testing::AllOf(HasSubstr("Suite.json"), HasSubstr("scenes[0].scene"), HasSubstr("Gym.json")));
  EXPECT_THAT(message(R"({"name": "s", "scenes": [{"venue": "lab", "scene": "Lab.json"},
                                                   {"venue": "lab", "scene": "Lab.json"}]})"),
              HasSubstr("scenes[1].venue"));
  EXPECT_THAT(message(R"({"name": "s", "scenes": [{"venue": "a/b", "scene": "Lab.json"}]})"),
              HasSubstr("scenes[0].venue"));
  EXPECT_THAT(message(R"({"name": "s", "scenes": []})"), HasSubstr("'scenes'"));
  EXPECT_THAT(message(R"({"name": "s", "scenes": [{"venue": "lab", "scene": "Lab.json"}], "seeds": 3})"),
              HasSubstr("'seeds'"));
  EXPECT_THAT(message(R"({"name": "s", "scenes": [{"venue": "lab"}]})"), HasSubstr("scenes[0]"));
  EXPECT_THAT(message("{\"name\": \"s\",\n \"scenes\": [}"), HasSubstr("Suite.json"));
  EXPECT_EQ(loadSuite(dir.write("Suite.json", R"({"name": "s", "scenes": [{"venue": "lab", "scene": "Lab.json"}]})"))
                .venues.at(0)
                .sceneFile,
            dir.path / "Lab.json");
}

namespace
{
/** A match with ambiguity events on whose figures are set by hand. */
MatchOutcome match(std::uint32_t seed, double correct, int kidnaps, int kidnapsRecovered, double longest)
{
  MatchOutcome m;
  m.seed = seed;
  m.rules.ambiguity.enabled = true;
  m.teams.resize(2);
  m.all.statistics.correctShare = correct;
  for(double share : {correct, correct - 0.1})
  {
    RobotOutcome r;
    r.statistics.correctShare = share;
    m.robots.push_back(r);
  }
  for(int k = 0; k < kidnaps; ++k)
  {
    RecoveryOutcome r;
    r.type = DisturbanceType::mirrorKidnap;
    r.outcome = k < kidnapsRecovered ? Recovery::recovered : Recovery::notRecovered;
    r.recoveryTime = k < kidnapsRecovered ? 4.0 : -1.0;
    m.all.statistics.recoveries.push_back(r);
  }
  for(DisturbanceType type : disturbanceTypes())
  {
    KindRecovery kind;
    kind.kind = type;
    if(type == DisturbanceType::mirrorKidnap)
    {
      kind.events = kidnaps;
      kind.judged = {kidnaps, kidnaps, kidnaps};
      kind.recovered = {kidnapsRecovered, kidnapsRecovered, kidnapsRecovered};
      kind.within10 = static_cast<double>(kidnapsRecovered) / kidnaps;
    }
    m.ambiguity.all.kinds.push_back(kind);
  }
  m.ambiguity.all.wrongFlips = seed == 2 ? 1 : 0;
  m.ambiguity.all.longestFlipped = longest;
  return m;
}
} // namespace

TEST(SuiteReport, ARowPoolsTheEventsAndSpreadsTheSharesOverTheMatches)
{
  const std::vector<MatchOutcome> matches = {match(1, 0.9, 4, 3, 2.5), match(2, 0.7, 6, 6, 12.0)};
  const SuiteRow row = suiteRow("lab", "Compass", matches, StatisticsParameters{});
  EXPECT_EQ(row.matches, 2);
  EXPECT_NEAR(row.correctShare.mean, 0.8, 1e-12);
  EXPECT_NEAR(row.correctShare.sd, std::sqrt(0.02), 1e-12); // (0.1^2 + 0.1^2) / (2 - 1)
  EXPECT_NEAR(row.worstRobotCorrectShare, 0.6, 1e-12);
  EXPECT_EQ(row.mirrorKidnap.pooled.events, 10);
  EXPECT_EQ(row.mirrorKidnap.pooled.recovered[1], 9);
  EXPECT_NEAR(row.mirrorKidnap.pooled.within10, 0.9, 1e-12);
  EXPECT_NEAR(row.mirrorKidnap.within10.mean, (0.75 + 1.0) / 2.0, 1e-12);
  EXPECT_NEAR(row.wrongFlips.mean * row.wrongFlips.n, 1.0, 1e-12);
  EXPECT_EQ(row.longestFlipped.max, 12.0);
  EXPECT_EQ(row.restart.pooled.events, 0);
}

TEST(SuiteReport, TheTableReadsEachVenuesReportsAndAddsTheSuitesRows)
{
  TempFolder dir;
  dir.write("Scenes/A.json", "{}");
  dir.write("Scenes/B.json", "{}");
  const std::filesystem::path file =
      dir.write("Scenes/Suite.json",
                R"({"name": "two", "scenes": [{"venue": "a", "scene": "A.json"}, {"venue": "b", "scene": "B.json"}]})");
  const VenueSuite suite = loadSuite(file);
  ReportHeader header;
  header.duration = 60.f;
  header.playersPerTeam = 2;
  const auto write = [&](const std::string& venue, const std::string& scenario, std::vector<MatchOutcome> matches)
  {
    header.scene = venue;
    header.seeds = {1, 2};
    writeJsonFile(dir.path / "out" / venue / scenario / "report.json",
                  makeReport(header, std::move(matches), StatisticsParameters{}));
  };
  write("a", "Compass", {match(1, 1.0, 2, 2, 0.0), match(2, 0.9, 2, 1, 3.0)});
  // b's Compass report is missing: an error naming it.
  EXPECT_THAT(errorOf([&] { suiteTable(suite, {"Compass"}, dir.path / "out"); }),
              ::testing::AllOf(HasSubstr("b/Compass/report.json"), HasSubstr("Make/evaluate.sh")));
  write("b", "Compass", {match(1, 0.5, 2, 0, 30.0), match(2, 0.7, 2, 2, 1.0)});
  const SuiteTable table = suiteTable(suite, {"Compass"}, dir.path / "out");
  ASSERT_EQ(table.rows.size(), 3u);
  EXPECT_EQ(table.rows[0].venue, "a");
  EXPECT_EQ(table.rows[1].venue, "b");
  EXPECT_EQ(table.rows[2].venue, "suite");
  EXPECT_EQ(table.rows[2].matches, 4);
  EXPECT_NEAR(table.rows[2].correctShare.mean, (1.0 + 0.9 + 0.5 + 0.7) / 4.0, 1e-12);
  EXPECT_EQ(table.rows[2].mirrorKidnap.pooled.recovered[1], 5);
  EXPECT_EQ(table.rows[2].mirrorKidnap.pooled.judged[1], 8);
  EXPECT_EQ(table.rows[2].longestFlipped.max, 30.0);
  const std::string md = suiteMarkdown(table);
  EXPECT_THAT(md, HasSubstr("62.5 % (5/8)"));
  EXPECT_THAT(md, HasSubstr("**suite**"));
  // A venue played with another duration does not fit the table.
  header.duration = 30.f;
  write("b", "Compass", {match(1, 0.5, 2, 0, 30.0)});
  EXPECT_THAT(errorOf([&] { suiteTable(suite, {"Compass"}, dir.path / "out"); }), HasSubstr("b/Compass/report.json"));
}
} // namespace tessera
