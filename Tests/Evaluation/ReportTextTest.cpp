// The reports' text from a small synthetic report whose numbers are chosen by hand: two
// matches, one robot a team; each expected line is written out as it must appear.
#include "Evaluation/ReportText.h"

#include <gtest/gtest.h>

#include <cmath>

namespace tessera
{
namespace
{
DirectionStatistics statistics(double correct)
{
  DirectionStatistics s;
  s.correctShare = correct;
  s.flippedShare = 1.0 - correct;
  s.positionError.median = 0.1234;
  s.positionError.p95 = 0.5;
  s.orientationError.median = 0.05; // 2.86 degrees
  s.compassRejectsMirror = 0.75;    // no compassPeakError: NaN
  s.falls = 2;
  s.penalties = 1;
  s.recovered = 2;
  s.notRecovered = 1;
  s.interrupted = 1;
  s.recoveryRate = 2.0 / 3.0;
  s.recoveryTime.median = 1.5;
  return s;
}

/** Team 1 correct for `correct1` of the time and team 2 always; goals as given. */
MatchOutcome match(std::uint32_t seed, double correct1, int goals1, int goals2)
{
  MatchOutcome m;
  m.seed = seed;
  m.score = {goals1, goals2};
  m.teams.resize(2);
  for(int t = 0; t < 2; ++t)
  {
    m.teams[t].team = t + 1;
    m.teams[t].goals = m.score[t];
    m.teams[t].statistics = statistics(t == 0 ? correct1 : 1.0);
    m.robots.push_back({t + 1, 1, 3, m.teams[t].statistics});
  }
  m.all.goals = goals1 + goals2;
  m.all.statistics = statistics(0.5 * (correct1 + 1.0));
  RefereeEvent goal{RefereeEventType::goal, 12.34, 12.34, 0, 1, 1, RefereeDetail::goal, 1, 11.5, true};
  RefereeEvent fall{RefereeEventType::fall, 20.0, 22.0, 1, 2, 1, RefereeDetail::stumble};
  RefereeEvent phase{RefereeEventType::phase, 30.0, 30.0, -1, 0, 0, RefereeDetail::finished};
  m.events = {goal, fall, phase};
  return m;
}

Report report()
{
  ReportHeader header;
  header.scene = "Lab2012";
  header.scenario = "Compass";
  header.robot = "Default";
  header.location = "Lab2012";
  header.duration = 60.f;
  header.playersPerTeam = 1;
  header.seeds = {1, 2};
  return makeReport(header, {match(1, 0.9, 2, 0), match(2, 0.8, 1, 0)}, {});
}

ReportTiming timing()
{
  MatchTiming m;
  m.seed = 1;
  m.robots = 2;
  m.wallTime = 20.04;
  m.realTimeFactor = 3.0;
  m.realTimeFactorPerCpuSecond = 2.5;
  m.wallTimeIn = {10.0, 5.0, 4.96};
  ReportTiming t;
  t.matches = {m};
  return t;
}

/** Whether `line` is one of the lines of `text`. */
testing::AssertionResult hasLine(const std::string& text, const std::string& line)
{
  if(("\n" + text).find("\n" + line + "\n") != std::string::npos)
    return testing::AssertionSuccess();
  return testing::AssertionFailure() << "no line\n" << line << "\nin\n" << text;
}
} // namespace

TEST(ReportText, SummaryTableOfTheReportHasMeanSpreadAndRangeInEachUnit)
{
  const std::string md = reportMarkdown(report(), timing());
  EXPECT_TRUE(hasLine(md, "# simmatch: Lab2012, scenario Compass"));
  EXPECT_TRUE(hasLine(md, "2 matches of 60 simulated s, seeds [1,2], 1 robot a team, robot configuration Default, "
                          "location Lab2012."));
  EXPECT_TRUE(hasLine(md, "|  | team 1 | team 2 | all robots |"));
  EXPECT_TRUE(hasLine(md, "|---|--:|--:|--:|"));
  // Team 1: 90 and 80 %, sd 7.07 %; team 2 100 % twice; all robots 95 and 90 %, sd 3.54 %.
  EXPECT_TRUE(hasLine(md,
                      "| correct direction | 85.0 % ± 7.1 % [80.0 %, 90.0 %] | 100.0 % ± 0.0 % [100.0 %, 100.0 %] | "
                      "92.5 % ± 3.5 % [90.0 %, 95.0 %] |"));
  EXPECT_TRUE(hasLine(md,
                      "| position error median | 0.123 m ± 0.000 m [0.123 m, 0.123 m] | 0.123 m ± 0.000 m [0.123 m, "
                      "0.123 m] | 0.123 m ± 0.000 m [0.123 m, 0.123 m] |"));
  EXPECT_TRUE(hasLine(md, "| compass peak error median | – | – | – |"));
  // Goals 2 and 1: mean 1.5, sd 0.71; a count with a fraction gets two decimals.
  EXPECT_TRUE(hasLine(md, "| goals | 1.50 ± 0.71 [1, 2] | 0 ± 0 [0, 0] | 1.50 ± 0.71 [1, 2] |"));
}

TEST(ReportText, TargetsAreJudgedOnTheMeansOfAllRobots)
{
  const std::string md = reportMarkdown(report(), timing());
  EXPECT_TRUE(hasLine(md, "## Targets (all robots, mean over the matches)"));
  EXPECT_TRUE(hasLine(md, "| correct playing direction >= 99 % of playing time | 92.5 % | missed |"));
  EXPECT_TRUE(hasLine(md, "| no own goals | 0 | met |"));
  EXPECT_TRUE(hasLine(md, "| recovery to the correct side after >= 99 % of falls and penalties | 66.7 % | missed |"));
  EXPECT_TRUE(hasLine(md, "| real-time factor >= 3x (1 robot a team, upper camera at 30 Hz) | 3.00x | met |"));
  EXPECT_EQ(md.find("issue"), std::string::npos);
}

TEST(ReportText, EachMatchHasItsTableEventsAndPlots)
{
  const std::string md = reportMarkdown(report(), timing());
  EXPECT_TRUE(hasLine(md, "### Seed 1: 2 : 0 (own goals 0 / 0)"));
  EXPECT_TRUE(hasLine(md, "| team 1 | 90.0 % | 10.0 % | 0.123 m | 0.500 m | 2.9° | – | 75.0 % | 66.7 % | 1.5 s | 2 | "
                          "1 | 2/3 (+1) |"));
  EXPECT_TRUE(hasLine(md,
                      "|   #1 (team 2) | 100.0 % | 0.0 % | 0.123 m | 0.500 m | 2.9° | – | 75.0 % | 66.7 % | 1.5 s | "
                      "2 | 1 | 2/3 (+1) |"));
  // The goal 0.84 s after the kick; the phase is left out.
  EXPECT_TRUE(hasLine(md, "Events: 12.3 s goal for team 1 (last touched by team 1 #1) kicked 0.8 s before; 20.0 s fall "
                          "team 2 #1 (stumble)."));
  EXPECT_TRUE(hasLine(md, "Plots: [field](match-2/field.png), [timeline](match-2/timeline.png), "
                          "[camera](match-2/camera.png); tracks: [match-2/tracks.csv](match-2/tracks.csv)."));
  EXPECT_TRUE(hasLine(md, "| 1 | 2 | 1 | 20.0 s | 3.00x | 2.50x | 10.0 / 5.0 / 5.0 s |"));
  // Not known how the matches ran: no line about the processes.
  EXPECT_EQ(md.find("Matches ran in"), std::string::npos);
}

TEST(ReportText, ComparisonPutsTheScenariosSideBySide)
{
  const Report a = report();
  Report b = report();
  b.summary.all.correctShare = spread({1.0});
  const std::string md = comparisonMarkdown(makeComparison({"Compass", "NoCompass"}, {a, b}));
  EXPECT_TRUE(hasLine(md, "# Comparison on Lab2012, seeds [1,2]"));
  EXPECT_TRUE(hasLine(md, "## all robots"));
  EXPECT_TRUE(hasLine(md, "|  | Compass | NoCompass |"));
  EXPECT_TRUE(hasLine(md, "| correct direction | 92.5 % ± 3.5 % [90.0 %, 95.0 %] | 100.0 % |"));
  // All robots first, then the teams.
  EXPECT_LT(md.find("## all robots"), md.find("## team 1"));
  EXPECT_LT(md.find("## team 1"), md.find("## team 2"));
}

TEST(ReportText, TerminalTableAlignsColumnsByCodePoints)
{
  EXPECT_EQ(alignedTable({"", "a", "bb"}, {{"x", "1", "–"}, {"long", "10", "2"}}), "       a  bb\n"
                                                                                   "------------\n"
                                                                                   "x      1   –\n"
                                                                                   "long  10   2\n");
  // Columns as wide as their labels, but goals' ("1.50 ± 0.71") and the first ("all robots").
  const std::string table = summaryTable(report());
  EXPECT_EQ(
      table.substr(0, table.find('\n')),
      "            correct direction  position error median  orientation error median  compass peak error median  "
      "compass rejects mirror  recovered after disturbance        goals  own goals  own goals while flipped");
  EXPECT_TRUE(hasLine(table, "team 1         85.0 % ± 7.1 %      0.123 m ± 0.000 m               2.9° ± 0.0°          "
                             "                –          75.0 % ± 0.0 %               66.7 % ± 0.0 %  1.50 ± 0.71      "
                             "0 ± 0                    0 ± 0"));
}

TEST(ReportText, NumbersInTheirUnits)
{
  EXPECT_EQ(format(0.12345, Headline::share), "12.3 %");
  EXPECT_EQ(format(0.0314, Headline::metres), "0.031 m");
  EXPECT_EQ(format(M_PI / 2, Headline::radians), "90.0°");
  EXPECT_EQ(format(2.0, Headline::count), "2");
  EXPECT_EQ(format(std::nan(""), Headline::seconds), "–");
  EXPECT_EQ(format(Spread{}, Headline::share), "–");
  EXPECT_EQ(format(spread({0.5, std::nan("")}), Headline::share, true), "50.0 %"); // one value: no spread
}
} // namespace tessera
