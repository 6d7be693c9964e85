// A short simulated match end to end: Lab2012, one robot a team at 320 x 240 (the
// Regression robot), the Oracle scenario (the compass on the pose from ground truth), with
// frequent stumbles and random penalties so that the seed matters. The same seed twice
// gives the same report byte for byte; another seed another one; what the statistics say
// agrees with the referee's events; the plots are written.
#include "Evaluation/MatchPlots.h"
#include "Evaluation/ReportText.h"
#include "Framework/Config.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

namespace tessera
{
namespace
{
MatchSetup shortMatch(std::uint32_t seed)
{
  MatchSetup setup;
  setup.scene = TESSERA_SOURCE_DIR "/Scenes/Lab2012.json";
  setup.configRoot = TESSERA_SOURCE_DIR "/Config";
  setup.robot = "Regression";
  setup.scenario = "Oracle";
  setup.seed = seed;
  setup.playersPerTeam = 1;
  MatchRules rules;
  rules.duration = 20.f;
  rules.initialTime = 1.f;
  rules.setTime = 1.f;
  rules.randomFallRate = 12.f;
  rules.penalties.illegalRate = 6.f;
  rules.penalties.removalTime = 3.f;
  setup.rules = rules;
  return setup;
}

std::string report(const MatchResult& m)
{
  const StatisticsParameters p;
  return nlohmann::json(makeReport({}, {matchOutcome(m, p)}, p)).dump(2);
}

/** A camera sample as the first run handed it over. */
struct Sample
{
  int robot;
  double time;
  int imageWidth;
  std::size_t tiles;
};

std::vector<Sample>& firstRunSamples()
{
  static std::vector<Sample> samples;
  return samples;
}

/** Seed 3, handing its camera samples over (for the viewer) as they are taken. */
const MatchResult& firstRun()
{
  static const MatchResult result = []
  {
    MatchSetup setup = shortMatch(3);
    setup.cameraSample = [](const CameraSnapshot& s) {
      firstRunSamples().push_back({s.robot, s.time, s.image.width, s.tiles.tiles.size()});
    };
    return runMatch(setup);
  }();
  return result;
}
} // namespace

TEST(Match, SameSeedSameReportOtherSeedOtherReport)
{
  const MatchResult& a = firstRun();
  const MatchResult b = runMatch(shortMatch(3)); // without taking camera samples: the same match
  EXPECT_EQ(report(a), report(b));
  // A robot's camera samples: in each whole second in which it is not always penalized, its first frame that is not.
  std::size_t withTiles = 0;
  for(int robot = 0; robot < 2; ++robot)
  {
    std::vector<double> expected;
    for(const RobotFrame& f : a.robots[static_cast<std::size_t>(robot)].track.frames)
      if(!f.penalized && (expected.empty() || std::floor(f.time + 1e-9) > std::floor(expected.back() + 1e-9)))
        expected.push_back(f.time);
    std::vector<double> sampled;
    for(const Sample& s : firstRunSamples())
      if(s.robot == robot)
      {
        sampled.push_back(s.time);
        EXPECT_EQ(s.imageWidth, 320);
        withTiles += s.tiles > 0 ? 1 : 0;
      }
    EXPECT_EQ(sampled, expected) << "robot " << robot;
    EXPECT_GE(sampled.size(), 10u); // penalized for 3 s at a time: most seconds have a sample
  }
  EXPECT_GT(withTiles, 10u);
  const MatchResult c = runMatch(shortMatch(4));
  EXPECT_NE(report(a), report(c));
  // The timings are kept apart from the report: they differ between runs.
  EXPECT_FALSE(nlohmann::json(matchOutcome(a, {})).contains("wallTime"));
  EXPECT_GT(matchTiming(a).realTimeFactor, 0.0);
}

TEST(Match, FramesAtThirtyHertzAgreeWithTheRefereeAndAreReported)
{
  const MatchResult& m = firstRun();
  ASSERT_EQ(m.robots.size(), 2u);
  EXPECT_NEAR(m.simulatedTime, 20.0, 0.011);
  for(const MatchRobot& r : m.robots)
  {
    const std::vector<RobotFrame>& frames = r.track.frames;
    // One frame every 1/30 s, on the 10 ms steps: 600 frames in 20 s.
    EXPECT_NEAR(static_cast<double>(frames.size()), 600.0, 1.0);
    for(std::size_t i = 1; i < frames.size(); ++i)
      ASSERT_LE(frames[i].time - frames[i - 1].time, 0.041);
    // The pose comes from ground truth in the Oracle scenario: never flipped, no error.
    const DirectionStatistics s = computeStatistics(std::span<const RobotTrack>(&r.track, 1), {});
    EXPECT_NEAR(s.correctShare, 1.0, 1e-12);
    EXPECT_NEAR(s.positionError.p95, 0.0, 1e-6);
    // Every frame flagged penalized lies in one of the referee's penalties for this robot, and back.
    for(const RobotFrame& f : frames)
    {
      bool inPenalty = false;
      for(const Disturbance& d : r.track.disturbances)
        inPenalty = inPenalty || (d.type == DisturbanceType::penalty && f.time >= d.start - 1e-9 &&
                                  (d.end < 0.0 || f.time < d.end - 1e-9));
      ASSERT_EQ(f.penalized, inPenalty) << "t = " << f.time;
    }
  }
  int penalties = 0, falls = 0;
  for(const RefereeEvent& e : m.events)
  {
    penalties += e.type == RefereeEventType::penalty ? 1 : 0;
    falls += e.type == RefereeEventType::fall ? 1 : 0;
  }
  // 12 stumbles and 6 calls a minute for 2 robots during ~18 s of PLAYING: some of each.
  EXPECT_GT(falls, 0);
  EXPECT_GT(penalties, 0);
  const MatchOutcome o = matchOutcome(m, {});
  EXPECT_EQ(o.all.statistics.falls, falls);
  EXPECT_EQ(o.all.statistics.penalties, penalties);
  EXPECT_EQ(o.teams[0].goals, m.score[0]);

  // Reports and plots (in the same test: under ctest every test is a process that plays its own match).
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "tessera-match-test";
  std::filesystem::remove_all(dir);
  writeMatchPlots(m, {}, dir / "match-3");
  for(const char* file : {"field.png", "timeline.png", "camera.png", "tracks.csv"})
    EXPECT_GT(std::filesystem::file_size(dir / "match-3" / file), 1000u) << file;
  std::string header;
  std::getline(std::ifstream(dir / "match-3" / "tracks.csv"), header);
  EXPECT_NE(header.find(",compass_true_mass,ball_x,ball_y"), std::string::npos) << header;
  ASSERT_TRUE(m.snapshot.valid);
  EXPECT_GE(m.snapshot.pdf.tilesUsed, 4);
  const Report r = makeReport({}, {matchOutcome(m, {})}, {});
  EXPECT_NEAR(r.summary.all.correctShare.mean, 1.0, 1e-12);
  ReportTiming timing;
  timing.matches = {matchTiming(m)};
  const std::string md = reportMarkdown(r, timing);
  EXPECT_NE(md.find("| correct direction | 100.0 %"), std::string::npos);
  EXPECT_NE(md.find("## Definitions"), std::string::npos);
  EXPECT_NE(summaryTable(r).find("all robots"), std::string::npos);
  EXPECT_NE(comparisonMarkdown(makeComparison({"A", "B"}, {r, r})).find("| correct direction | 100.0 % | 100.0 % |"),
            std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(Match, RobotsPlayInTheLocationTheSceneNames)
{
  // Hall2024 under another name: its robots get Config/Locations/Hall2024 (a 9 x 6 m field,
  // as the scene's), whatever the scene is called.
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "tessera-match-location";
  std::filesystem::create_directories(dir / "Scenes");
  std::filesystem::create_directories(dir / "Assets");
  std::error_code exists;
  std::filesystem::create_directory_symlink(TESSERA_SOURCE_DIR "/Assets/Backdrops", dir / "Assets" / "Backdrops",
                                            exists);
  nlohmann::json scene = readJsonFile(TESSERA_SOURCE_DIR "/Scenes/Hall2024.json");
  scene["name"] = "Elsewhere";
  std::ofstream(dir / "Scenes" / "Elsewhere.json") << scene.dump();
  MatchSetup setup = shortMatch(1);
  setup.scene = dir / "Scenes" / "Elsewhere.json";
  setup.rules->duration = 3.f;
  const MatchResult m = runMatch(setup);
  EXPECT_EQ(m.scene.name, "Elsewhere");
  EXPECT_EQ(m.location, "Hall2024");
  EXPECT_FLOAT_EQ(m.scene.field.fieldLength, 9.f);
  std::filesystem::remove_all(dir);
}

TEST(Match, BadSetupsAreReportedByName)
{
  MatchSetup setup = shortMatch(1);
  setup.scenario = "NoSuchScenario";
  try
  {
    runMatch(setup);
    FAIL() << "no error";
  }
  catch(const ConfigError& e)
  {
    EXPECT_NE(std::string(e.what()).find("NoSuchScenario"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("available: "), std::string::npos);
  }
  setup = shortMatch(1);
  setup.location = "Hall2024"; // a 9 x 6 m field for a 2012 scene
  try
  {
    runMatch(setup);
    FAIL() << "no error";
  }
  catch(const ConfigError& e)
  {
    EXPECT_NE(std::string(e.what()).find("select a matching location"), std::string::npos);
  }
}

TEST(Match, GoalEventsNameTheCreditedTeamAndTheLastToucher)
{
  // No frames needed: the events line of report.md comes from the referee's events alone.
  MatchResult m;
  m.scene = loadScene(TESSERA_SOURCE_DIR "/Scenes/Lab2012.json");
  m.robots = {{1, 2, {}}, {2, 2, {}}};
  RefereeEvent own{RefereeEventType::goal, 48.0, 48.0, 0, 1, 2, RefereeDetail::ownGoal, 2, 47.5, false};
  RefereeEvent plain{RefereeEventType::goal, 90.0, 90.0, 1, 2, 2, RefereeDetail::goal, 2, 88.8, true};
  RefereeEvent untouched{RefereeEventType::goal, 120.0, 120.0, -1, 0, 0, RefereeDetail::goal, 1};
  m.events = {own, plain, untouched};
  const std::string md = reportMarkdown(makeReport({}, {matchOutcome(m, {})}, {}), {});
  EXPECT_NE(md.find("48.0 s goal for team 2 (own goal, last touched by team 1 #2) by contact 0.5 s before"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("90.0 s goal for team 2 (last touched by team 2 #2) kicked 1.2 s before"), std::string::npos);
  EXPECT_NE(md.find("120.0 s goal for team 1 (untouched since the restart)"), std::string::npos);
}
} // namespace tessera
