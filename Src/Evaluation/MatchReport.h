// The report over matches of one scenario (report.json): the options they ran with, the
// definitions of the statistics, every match's outcome, and for team 1, team 2 and all
// robots the mean, standard deviation, minimum and maximum over the matches of each
// headline number; its wall-clock numbers apart (timing.json). For several scenarios on
// the same seeds, their summaries side by side (compare.json). ReportText.h writes them as
// Markdown, MatchPlots.h draws each match.
#pragma once

#include "Evaluation/MatchOutcome.h"

#include <filesystem>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace tessera
{
/** Mean, sample standard deviation, minimum and maximum of the finite values among n; NaN if there are none. */
struct Spread
{
  int n = 0;
  double mean = std::numeric_limits<double>::quiet_NaN();
  double sd = std::numeric_limits<double>::quiet_NaN();
  double min = std::numeric_limits<double>::quiet_NaN();
  double max = std::numeric_limits<double>::quiet_NaN();
};
TESSERA_SERIALIZE(Spread, n, mean, sd, min, max)

Spread spread(const std::vector<double>& values);

/** A team's or all robots' headline numbers over the matches. */
struct HeadlineSpreads
{
  Spread correctShare, flippedShare, positionErrorMedian, positionErrorP95, orientationErrorMedian, orientationErrorP95,
      compassPeakErrorMedian, compassPeakErrorP95, compassRejectsMirror, compassFrameShare, recoveryRate,
      recoveryTimeMedian, disturbances, falls, penalties, goals, ownGoals, ownGoalsWhileFlipped;
};

/** A headline number: its key in the reports, how it is shown, where it is in a match and in the summary. */
struct Headline
{
  enum Unit
  {
    share,
    metres,
    radians,
    seconds,
    count
  };
  const char* key;
  const char* label;
  Unit unit;
  double (*of)(const GroupOutcome& group);
  Spread HeadlineSpreads::*spread;
};
/** In the order of the reports' rows. */
const std::vector<Headline>& headlines();

/** Keyed by the headlines' keys. */
void to_json(nlohmann::json& j, const HeadlineSpreads& spreads);

struct ReportSummary
{
  HeadlineSpreads team1, team2, all;
};
void to_json(nlohmann::json& j, const ReportSummary& summary);

/** A group of robots the summaries are over: its key in the reports, its name in text, where it is in a summary and in
 * a match. */
struct SummaryGroup
{
  const char* key;
  const char* name;
  HeadlineSpreads ReportSummary::*spreads;
  const GroupOutcome& (*of)(const MatchOutcome& match);
};
/** team 1, team 2, all robots. */
const std::vector<SummaryGroup>& summaryGroups();

/** A kind of disturbance over the matches: its recoveries pooled, and the shares' spread over the matches. */
struct KindSummary
{
  KindRecovery pooled; // of all robots' events of all matches together
  Spread within5, within10, within30;
};
TESSERA_SERIALIZE(KindSummary, pooled, within5, within10, within30)

/** All robots' figures per kind of disturbance (AmbiguityStatistics.h) over the matches with ambiguity events on. */
struct AmbiguitySummary
{
  int matches = 0;
  std::vector<KindSummary> kinds; // every DisturbanceType, in its order
  Spread wrongFlips, flippedShare, ownGoalsWhileFlipped;
  Spread longestFlipped; // s, each match's longest flipped stretch of any robot (max: the worst match)
};
TESSERA_SERIALIZE(AmbiguitySummary, matches, kinds, wrongFlips, flippedShare, ownGoalsWhileFlipped, longestFlipped)

/** Over those of `matches` that had ambiguity events on; none if no match had. */
std::optional<AmbiguitySummary> ambiguitySummary(const std::vector<MatchOutcome>& matches);

/** What the matches ran with. */
struct ReportHeader
{
  std::string report = "simmatch";
  std::string scene, sceneFile, scenario, robot, location;
  float duration = 0.f; // simulated s of each match
  int playersPerTeam = 0;
  std::vector<std::uint32_t> seeds;
};
TESSERA_SERIALIZE(ReportHeader, report, scene, sceneFile, scenario, robot, location, duration, playersPerTeam, seeds)

/** A match of a report's set that is not in it: its process failed (with the error), or no run has it. */
struct UnplayedMatch
{
  std::uint32_t seed = 1;
  std::string error; // "" for a missing match
};
TESSERA_SERIALIZE(UnplayedMatch, seed, error)

struct Report
{
  ReportHeader header;
  std::string revision;      // the code's (App.h; "" if not known)
  nlohmann::json parameters; // the effective ones that differ from the defaults (EffectiveParameters.h)
  std::vector<UnplayedMatch> failed, missing;     // of the set, not among `matches`
  std::map<std::string, std::string> definitions; // statisticsDefinitions()
  StatisticsParameters statisticsParameters;
  std::vector<MatchOutcome> matches; // in seed order
  ReportSummary summary;
  std::optional<AmbiguitySummary> ambiguity; // with ambiguity events only (then definitions have theirs too)
};
/** The header's fields, then definitions, statisticsParameters, matches, summary and (if any) ambiguitySummary;
 * revision and parameters if known, failedMatches and missingMatches if there are any. */
void to_json(nlohmann::json& j, const Report& report);

/** The report over `matches` (in seed order), with the summary over them. */
Report makeReport(const ReportHeader& header, std::vector<MatchOutcome> matches,
                  const StatisticsParameters& parameters);

/** The wall-clock side of a report (its timing.json). */
struct ReportTiming
{
  std::vector<MatchTiming> matches;
  int jobs = 0; // matches that ran at once (0: not known)
  int threadsPerMatch = 1;
  int cores = 0;
  double totalWallTime = 0.0;                                           // s, all matches of the run
  double meanRealTimeFactor = std::numeric_limits<double>::quiet_NaN(); // meanRealTimeFactor(matches)
};
TESSERA_SERIALIZE(ReportTiming, matches, jobs, threadsPerMatch, cores, totalWallTime, meanRealTimeFactor)

/** Side by side: for each group and headline number, each scenario's spread over the same seeds. */
struct Comparison
{
  std::vector<std::string> scenarios;
  std::vector<std::uint32_t> seeds;
  std::string scene;
  std::vector<ReportSummary> summaries;                   // one a scenario
  std::vector<std::optional<AmbiguitySummary>> ambiguity; // one a scenario
};
/** scenarios, seeds, scene and table[group][headline key][scenario]; ambiguity[scenario] if any has it. */
void to_json(nlohmann::json& j, const Comparison& comparison);

/** The comparison of `reports`, one a scenario, in the order of `scenarios`. */
Comparison makeComparison(const std::vector<std::string>& scenarios, const std::vector<Report>& reports);

/** A scenario's report and its timing. */
struct ScenarioReport
{
  Report report;
  ReportTiming timing;
};

/**
 * The report over the matches whose match.json and timing.json are in `matchFolders` (in
 * seed order). The header's seeds and location are taken from the matches; `timing` says
 * how they ran (its matches and their mean real-time factor are filled in).
 */
ScenarioReport readReport(ReportHeader header, const std::vector<std::filesystem::path>& matchFolders,
                          ReportTiming timing, const StatisticsParameters& parameters);
/** report.json, timing.json, report.md and report.html (ReportHtml.h) into `folder`. */
void writeReport(const ScenarioReport& report, const std::filesystem::path& folder);
/** compare.json, compare.md and compare.html into `folder`. */
void writeComparison(const Comparison& comparison, const std::filesystem::path& folder);

/** Writes text or JSON (2-space indented, newline at the end) to a file; throws on failure. */
void writeTextFile(const std::filesystem::path& file, const std::string& text);
void writeJsonFile(const std::filesystem::path& file, const nlohmann::json& json);
} // namespace tessera
