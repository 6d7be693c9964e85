// A short match with ambiguity events: Lab2012, one robot a team at 320 x 240 (the Regression
// robot), the Compass scenario, and one mirror kidnap a robot soon after PLAYING begins (a rate
// of 60 a minute, then 1000 s before the next). With the compass each kidnapped robot finds the
// correct side again; the kidnaps are in the events and in the statistics per kind; the same
// seed gives the same report.json byte for byte.
#include "Evaluation/MatchReport.h"

#include <gtest/gtest.h>

namespace tessera
{
namespace
{
MatchSetup kidnapMatch()
{
  MatchSetup setup;
  setup.scene = TESSERA_SOURCE_DIR "/Scenes/Lab2012.json";
  setup.configRoot = TESSERA_SOURCE_DIR "/Config";
  setup.robot = "Regression";
  setup.scenario = "Compass";
  setup.seed = 2;
  setup.playersPerTeam = 1;
  MatchRules rules = loadScene(setup.scene).match;
  rules.duration = 40.f;
  rules.ambiguity.enabled = true;
  rules.ambiguity.kidnapRate = 60.f;
  rules.ambiguity.restartRate = rules.ambiguity.turnedGetUpRate = 0.f;
  rules.ambiguity.minInterval = 1000.f;
  setup.rules = rules;
  return setup;
}

std::string reportJson(const MatchResult& m)
{
  const StatisticsParameters p;
  return nlohmann::json(makeReport({}, {matchOutcome(m, p)}, p)).dump(2);
}
} // namespace

TEST(AmbiguityMatch, WithTheCompassTheKidnappedRobotsRecoverAndTheSeedDecides)
{
  const MatchResult m = runMatch(kidnapMatch());
  int kidnaps = 0;
  for(const RefereeEvent& e : m.events)
    kidnaps += e.type == RefereeEventType::mirrorKidnap ? 1 : 0;
  EXPECT_EQ(kidnaps, 2); // one a robot
  const MatchOutcome o = matchOutcome(m, {});
  const KindRecovery& k = o.ambiguity.all.kinds.at(static_cast<std::size_t>(DisturbanceType::mirrorKidnap));
  EXPECT_EQ(k.events, 2);
  EXPECT_EQ(k.judged[2], 2);
  EXPECT_DOUBLE_EQ(k.within30, 1.0);
  for(const RecoveryOutcome& r : o.all.statistics.recoveries)
  {
    if(r.type == DisturbanceType::mirrorKidnap)
      EXPECT_EQ(r.outcome, Recovery::recovered) << "kidnap at " << r.start << " s";
  }
  const std::string report = reportJson(m);
  EXPECT_NE(report.find("\"mirrorKidnap\""), std::string::npos);
  EXPECT_NE(report.find("\"ambiguitySummary\""), std::string::npos);
  EXPECT_EQ(reportJson(runMatch(kidnapMatch())), report);
}
} // namespace tessera
