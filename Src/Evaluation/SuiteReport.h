// The venue suite's one table: for each venue of a VenueSuite and each scenario, what the
// matches Make/evaluate.sh played there with ambiguity events say (their report.json, as
// `simmatch --compare` writes it: <reports>/<venue>/<scenario>/report.json), and a last row a
// scenario over the whole suite. suite.json has every number, suite.md the table.
#pragma once

#include "Evaluation/MatchReport.h"
#include "Evaluation/VenueSuite.h"

#include <filesystem>
#include <string>
#include <vector>

namespace tessera
{
/** One venue's (or the whole suite's) figures for one scenario, all robots. */
struct SuiteRow
{
  std::string venue, scenario, scene; // venue "suite": every venue's matches together
  std::vector<std::uint32_t> seeds;   // of each venue
  int matches = 0;
  Spread correctShare;                                                      // of playing time, over the matches
  double worstRobotCorrectShare = std::numeric_limits<double>::quiet_NaN(); // of any robot in any match
  KindSummary mirrorKidnap, restart, turnedGetUp, fall, penalty;            // pooled over the matches, spread by match
  Spread wrongFlips, longestFlipped, ownGoalsWhileFlipped;                  // over the matches
};
TESSERA_SERIALIZE(SuiteRow, venue, scenario, scene, seeds, matches, correctShare, worstRobotCorrectShare, mirrorKidnap,
                  restart, turnedGetUp, fall, penalty, wrongFlips, longestFlipped, ownGoalsWhileFlipped)

struct SuiteTable
{
  std::string suite;
  std::vector<std::string> scenarios;
  float duration = 0.f; // s a match
  int playersPerTeam = 0;
  std::vector<SuiteRow> rows; // venue by venue in the suite's order, each scenario; then the suite's rows
};
TESSERA_SERIALIZE(SuiteTable, suite, scenarios, duration, playersPerTeam, rows)

/** The row of `matches` (one scenario's, with ambiguity events on; otherwise its ambiguity figures are empty). */
SuiteRow suiteRow(const std::string& venue, const std::string& scenario, const std::vector<MatchOutcome>& matches,
                  const StatisticsParameters& parameters);

/**
 * The table from <reports>/<venue>/<scenario>/report.json; an error naming the file if one is
 * missing or unreadable, or if the reports differ in duration, players or statistics parameters.
 */
SuiteTable suiteTable(const VenueSuite& suite, const std::vector<std::string>& scenarios,
                      const std::filesystem::path& reports);

/** suite.md: the table and what its columns mean. */
std::string suiteMarkdown(const SuiteTable& table);
} // namespace tessera
