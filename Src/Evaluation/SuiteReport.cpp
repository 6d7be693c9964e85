#include "Evaluation/SuiteReport.h"

#include "Evaluation/ReportText.h"
#include "Framework/Config.h"

#include <cmath>
#include <sstream>

namespace tessera
{
namespace
{
struct ScenarioRun
{
  ReportHeader header;
  StatisticsParameters parameters;
  std::vector<MatchOutcome> matches;
};

ScenarioRun readScenarioRun(const std::filesystem::path& file)
{
  if(!std::filesystem::is_regular_file(file))
    throw ConfigError(file.string() + ": no such report (play the suite first: Make/evaluate.sh)");
  nlohmann::json j = readJsonFile(file);
  nullsToNaN(j);
  ScenarioRun run;
  try
  {
    run.header = j.get<ReportHeader>();
    run.parameters = j.at("statisticsParameters").get<StatisticsParameters>();
    run.matches = j.at("matches").get<std::vector<MatchOutcome>>();
  }
  catch(const nlohmann::json::exception& e)
  {
    throw ConfigError(file.string() + ": not a simmatch report.json: " + e.what());
  }
  if(run.matches.empty())
    throw ConfigError(file.string() + ": key 'matches': empty");
  return run;
}

/** "92.3 % (12/13)": the share of events judged for `limit` that recovered within it. */
std::string recovered(const KindSummary& k, std::size_t limit)
{
  const KindRecovery& p = k.pooled;
  if(p.judged[limit] == 0)
    return p.events == 0 ? "–" : "– (0/0)";
  const double share = static_cast<double>(p.recovered[limit]) / p.judged[limit];
  return format(share, Headline::share) + " (" + std::to_string(p.recovered[limit]) + "/" +
         std::to_string(p.judged[limit]) + ")";
}

std::string total(const Spread& s)
{
  return s.n == 0 ? "–" : std::to_string(static_cast<long>(std::lround(s.mean * s.n)));
}

bool sameParameters(const StatisticsParameters& a, const StatisticsParameters& b)
{
  return nlohmann::json(a) == nlohmann::json(b);
}
} // namespace

SuiteRow suiteRow(const std::string& venue, const std::string& scenario, const std::vector<MatchOutcome>& matches,
                  const StatisticsParameters& parameters)
{
  const Report report = makeReport(ReportHeader{}, matches, parameters);
  SuiteRow row;
  row.venue = venue;
  row.scenario = scenario;
  row.matches = static_cast<int>(matches.size());
  row.correctShare = report.summary.all.correctShare;
  for(const MatchOutcome& m : matches)
    for(const RobotOutcome& r : m.robots)
      if(std::isfinite(r.statistics.correctShare) &&
         !(r.statistics.correctShare >= row.worstRobotCorrectShare)) // NaN at first
        row.worstRobotCorrectShare = r.statistics.correctShare;
  if(report.ambiguity)
  {
    const AmbiguitySummary& a = *report.ambiguity;
    const auto kind = [&](DisturbanceType type) { return a.kinds.at(static_cast<std::size_t>(type)); };
    row.mirrorKidnap = kind(DisturbanceType::mirrorKidnap);
    row.restart = kind(DisturbanceType::restart);
    row.turnedGetUp = kind(DisturbanceType::turnedGetUp);
    row.fall = kind(DisturbanceType::fall);
    row.penalty = kind(DisturbanceType::penalty);
    row.wrongFlips = a.wrongFlips;
    row.longestFlipped = a.longestFlipped;
    row.ownGoalsWhileFlipped = a.ownGoalsWhileFlipped;
  }
  return row;
}

SuiteTable suiteTable(const VenueSuite& suite, const std::vector<std::string>& scenarios,
                      const std::filesystem::path& reports)
{
  SuiteTable table;
  table.suite = suite.name;
  table.scenarios = scenarios;
  std::vector<std::vector<MatchOutcome>> all(scenarios.size());
  std::optional<StatisticsParameters> parameters;
  std::string first;
  for(const SuiteVenue& venue : suite.venues)
    for(std::size_t s = 0; s < scenarios.size(); ++s)
    {
      const std::filesystem::path file = reports / venue.venue / scenarios[s] / "report.json";
      const ScenarioRun run = readScenarioRun(file);
      if(!parameters)
      {
        parameters = run.parameters;
        table.duration = run.header.duration;
        table.playersPerTeam = run.header.playersPerTeam;
        first = file.string();
      }
      else if(!sameParameters(*parameters, run.parameters) || run.header.duration != table.duration ||
              run.header.playersPerTeam != table.playersPerTeam)
        throw ConfigError(file.string() + ": played with another duration, team size or statistics parameters than " +
                          first + "; play the whole suite with the same options");
      SuiteRow row = suiteRow(venue.venue, scenarios[s], run.matches, *parameters);
      row.scene = run.header.scene;
      row.seeds = run.header.seeds;
      table.rows.push_back(row);
      all[s].insert(all[s].end(), run.matches.begin(), run.matches.end());
    }
  for(std::size_t s = 0; s < scenarios.size(); ++s)
  {
    SuiteRow row = suiteRow("suite", scenarios[s], all[s], *parameters);
    row.scene = suite.name;
    table.rows.push_back(row);
  }
  return table;
}

std::string suiteMarkdown(const SuiteTable& t)
{
  std::ostringstream md;
  md << "# Venue suite '" << t.suite << "'\n\n"
     << "Each venue's matches of " << t.duration << " s, " << t.playersPerTeam
     << " robots a team, ambiguity events on, all robots; the rows \"suite\" pool every venue's matches.\n\n";
  const std::vector<std::string> head = {"venue",
                                         "scenario",
                                         "matches",
                                         "correct direction",
                                         "worst robot",
                                         "kidnaps recovered ≤ 10 s",
                                         "restarts correct ≤ 30 s",
                                         "turned get-ups recovered ≤ 10 s",
                                         "wrong flips",
                                         "longest flipped stretch",
                                         "own goals by flipped robots",
                                         "events: kidnaps / restarts / get-ups / falls / penalties"};
  std::vector<std::vector<std::string>> rows;
  for(const SuiteRow& r : t.rows)
    rows.push_back(
        {r.venue == "suite" ? "**suite**" : r.venue, r.scenario, std::to_string(r.matches),
         format(r.correctShare, Headline::share, true), format(r.worstRobotCorrectShare, Headline::share),
         recovered(r.mirrorKidnap, 1), recovered(r.restart, 2), recovered(r.turnedGetUp, 1), total(r.wrongFlips),
         r.longestFlipped.n == 0 ? "–" : format(r.longestFlipped.max, Headline::seconds), total(r.ownGoalsWhileFlipped),
         std::to_string(r.mirrorKidnap.pooled.events) + " / " + std::to_string(r.restart.pooled.events) + " / " +
             std::to_string(r.turnedGetUp.pooled.events) + " / " + std::to_string(r.fall.pooled.events) + " / " +
             std::to_string(r.penalty.pooled.events)});
  md << markdownTable(head, rows) << "\n"
     << "- **correct direction**: share of playing time with a valid, not flipped estimate (report.md's "
        "definitions), mean ± sd [min, max] over the matches; **worst robot**: the lowest of any robot in any match.\n"
     << "- **kidnaps, turned get-ups recovered ≤ 10 s; restarts correct ≤ 30 s**: of the events judged for that time "
        "(recovered, or watched long enough; see recoveredWithin in report.md) of all matches together, the share "
        "recovered to the correct side in time, and (recovered/judged).\n"
     << "- **wrong flips**, **own goals by flipped robots**: summed over the matches (see report.md's definitions).\n"
     << "- **longest flipped stretch**: the longest run of any robot in any match with a flipped estimate in game "
        "(longestFlipped in report.md).\n"
     << "- **events**: the events of each kind over all matches (a turned get-up's fall is not a fall).\n";
  return md.str();
}
} // namespace tessera
