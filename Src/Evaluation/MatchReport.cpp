#include "Evaluation/MatchReport.h"

#include "Evaluation/ReportHtml.h"
#include "Evaluation/ReportText.h"
#include "Framework/Config.h"

#include <algorithm>
#include <cmath>
#include <fstream>

namespace tessera
{
Spread spread(const std::vector<double>& values)
{
  std::vector<double> v;
  for(double x : values)
    if(std::isfinite(x))
      v.push_back(x);
  Spread s;
  s.n = static_cast<int>(v.size());
  if(v.empty())
    return s;
  double mean = 0.0;
  for(double x : v)
    mean += x / static_cast<double>(v.size());
  double sq = 0.0;
  for(double x : v)
    sq += (x - mean) * (x - mean);
  s.mean = mean;
  s.sd = v.size() > 1 ? std::sqrt(sq / static_cast<double>(v.size() - 1)) : 0.0;
  s.min = *std::min_element(v.begin(), v.end());
  s.max = *std::max_element(v.begin(), v.end());
  return s;
}

const std::vector<Headline>& headlines()
{
  using G = const GroupOutcome&;
  using H = HeadlineSpreads;
  static const std::vector<Headline> list = {
      {"correctShare", "correct direction", Headline::share, [](G g) { return g.statistics.correctShare; },
       &H::correctShare},
      {"flippedShare", "flipped", Headline::share, [](G g) { return g.statistics.flippedShare; }, &H::flippedShare},
      {"positionErrorMedian", "position error median", Headline::metres,
       [](G g) { return g.statistics.positionError.median; }, &H::positionErrorMedian},
      {"positionErrorP95", "position error p95", Headline::metres, [](G g) { return g.statistics.positionError.p95; },
       &H::positionErrorP95},
      {"orientationErrorMedian", "orientation error median", Headline::radians,
       [](G g) { return g.statistics.orientationError.median; }, &H::orientationErrorMedian},
      {"orientationErrorP95", "orientation error p95", Headline::radians,
       [](G g) { return g.statistics.orientationError.p95; }, &H::orientationErrorP95},
      {"compassPeakErrorMedian", "compass peak error median", Headline::radians,
       [](G g) { return g.statistics.compassPeakError.median; }, &H::compassPeakErrorMedian},
      {"compassPeakErrorP95", "compass peak error p95", Headline::radians,
       [](G g) { return g.statistics.compassPeakError.p95; }, &H::compassPeakErrorP95},
      {"compassRejectsMirror", "compass rejects mirror", Headline::share,
       [](G g) { return g.statistics.compassRejectsMirror; }, &H::compassRejectsMirror},
      {"compassFrameShare", "frames with enough tiles", Headline::share,
       [](G g) { return g.statistics.compassFrameShare; }, &H::compassFrameShare},
      {"recoveryRate", "recovered after disturbance", Headline::share, [](G g) { return g.statistics.recoveryRate; },
       &H::recoveryRate},
      {"recoveryTimeMedian", "recovery time median", Headline::seconds,
       [](G g) { return g.statistics.recoveryTime.median; }, &H::recoveryTimeMedian},
      {"disturbances", "falls + penalties + placements", Headline::count,
       [](G g) { return static_cast<double>(g.disturbances); }, &H::disturbances},
      {"falls", "falls", Headline::count, [](G g) { return static_cast<double>(g.statistics.falls); }, &H::falls},
      {"penalties", "penalties", Headline::count, [](G g) { return static_cast<double>(g.statistics.penalties); },
       &H::penalties},
      {"goals", "goals", Headline::count, [](G g) { return static_cast<double>(g.goals); }, &H::goals},
      {"ownGoals", "own goals", Headline::count, [](G g) { return static_cast<double>(g.ownGoals); }, &H::ownGoals},
      {"ownGoalsWhileFlipped", "own goals while flipped", Headline::count,
       [](G g) { return static_cast<double>(g.ownGoalsWhileFlipped); }, &H::ownGoalsWhileFlipped}};
  return list;
}

const std::vector<SummaryGroup>& summaryGroups()
{
  using M = const MatchOutcome&;
  static const std::vector<SummaryGroup> list = {
      {"team1", "team 1", &ReportSummary::team1, [](M m) -> const GroupOutcome& { return m.teams[0]; }},
      {"team2", "team 2", &ReportSummary::team2, [](M m) -> const GroupOutcome& { return m.teams[1]; }},
      {"all", "all robots", &ReportSummary::all, [](M m) -> const GroupOutcome& { return m.all; }}};
  return list;
}

void to_json(nlohmann::json& j, const HeadlineSpreads& spreads)
{
  j = nlohmann::json::object();
  for(const Headline& h : headlines())
    j[h.key] = spreads.*h.spread;
}

void to_json(nlohmann::json& j, const ReportSummary& summary)
{
  j = nlohmann::json::object();
  for(const SummaryGroup& g : summaryGroups())
    j[g.key] = summary.*g.spreads;
}

void to_json(nlohmann::json& j, const Report& report)
{
  j = report.header;
  j["definitions"] = report.definitions;
  j["statisticsParameters"] = report.statisticsParameters;
  j["matches"] = report.matches;
  j["summary"] = report.summary;
  if(report.ambiguity)
    j["ambiguitySummary"] = *report.ambiguity;
  if(!report.revision.empty())
    j["revision"] = report.revision;
  if(!report.parameters.is_null())
    j["parameters"] = report.parameters;
  if(!report.failed.empty())
    j["failedMatches"] = report.failed;
  if(!report.missing.empty())
    j["missingMatches"] = report.missing;
}

std::optional<AmbiguitySummary> ambiguitySummary(const std::vector<MatchOutcome>& matches)
{
  AmbiguitySummary a;
  std::vector<RecoveryOutcome> recoveries;
  std::vector<std::vector<KindRecovery>> byKind(disturbanceTypes().size());
  std::vector<double> flips, flipped, ownGoals, longest;
  std::vector<std::vector<double>> within[3];
  for(const MatchOutcome& m : matches)
  {
    if(!m.rules.ambiguity.enabled)
      continue;
    ++a.matches;
    const std::vector<RecoveryOutcome>& r = m.all.statistics.recoveries;
    recoveries.insert(recoveries.end(), r.begin(), r.end());
    flips.push_back(m.ambiguity.all.wrongFlips);
    flipped.push_back(m.ambiguity.all.flippedShare);
    ownGoals.push_back(m.all.ownGoalsWhileFlipped);
    longest.push_back(m.ambiguity.all.longestFlipped);
    for(std::size_t k = 0; k < m.ambiguity.all.kinds.size(); ++k)
    {
      const KindRecovery& kind = m.ambiguity.all.kinds[k];
      if(k < byKind.size())
        byKind[k].push_back(kind);
      const double shares[] = {kind.within5, kind.within10, kind.within30};
      for(int t = 0; t < 3; ++t)
      {
        within[t].resize(std::max(within[t].size(), m.ambiguity.all.kinds.size()));
        within[t][k].push_back(shares[t]);
      }
    }
  }
  if(a.matches == 0)
    return std::nullopt;
  const std::vector<DisturbanceType>& types = disturbanceTypes();
  for(std::size_t k = 0; k < types.size(); ++k)
  {
    KindSummary kind;
    kind.pooled = pooledRecovery(byKind[k], recoveries);
    kind.pooled.kind = types[k];
    Spread* spreads[] = {&kind.within5, &kind.within10, &kind.within30};
    for(int t = 0; t < 3; ++t)
      if(k < within[t].size())
        *spreads[t] = spread(within[t][k]);
    a.kinds.push_back(kind);
  }
  a.wrongFlips = spread(flips);
  a.flippedShare = spread(flipped);
  a.ownGoalsWhileFlipped = spread(ownGoals);
  a.longestFlipped = spread(longest);
  return a;
}

Report makeReport(const ReportHeader& header, std::vector<MatchOutcome> matches, const StatisticsParameters& parameters)
{
  Report report;
  report.header = header;
  report.definitions = statisticsDefinitions(parameters);
  report.statisticsParameters = parameters;
  report.matches = std::move(matches);
  report.ambiguity = ambiguitySummary(report.matches);
  if(report.ambiguity)
    report.definitions.merge(ambiguityDefinitions(parameters));
  for(const SummaryGroup& g : summaryGroups())
    for(const Headline& h : headlines())
    {
      std::vector<double> values;
      for(const MatchOutcome& m : report.matches)
        values.push_back(h.of(g.of(m)));
      report.summary.*g.spreads.*h.spread = spread(values);
    }
  return report;
}

void to_json(nlohmann::json& j, const Comparison& comparison)
{
  nlohmann::json table;
  for(const SummaryGroup& g : summaryGroups())
    for(const Headline& h : headlines())
      for(std::size_t k = 0; k < comparison.scenarios.size(); ++k)
        table[g.key][h.key][comparison.scenarios[k]] = comparison.summaries[k].*g.spreads.*h.spread;
  j = {{"scenarios", comparison.scenarios}, {"seeds", comparison.seeds}, {"scene", comparison.scene}, {"table", table}};
  for(std::size_t k = 0; k < comparison.scenarios.size() && k < comparison.ambiguity.size(); ++k)
    if(comparison.ambiguity[k])
      j["ambiguity"][comparison.scenarios[k]] = *comparison.ambiguity[k];
}

Comparison makeComparison(const std::vector<std::string>& scenarios, const std::vector<Report>& reports)
{
  Comparison c;
  c.scenarios = scenarios;
  if(!reports.empty())
  {
    c.seeds = reports.front().header.seeds;
    c.scene = reports.front().header.scene;
  }
  for(const Report& r : reports)
  {
    c.summaries.push_back(r.summary);
    c.ambiguity.push_back(r.ambiguity);
  }
  return c;
}

ScenarioReport readReport(ReportHeader header, const std::vector<std::filesystem::path>& matchFolders,
                          ReportTiming timing, const StatisticsParameters& parameters)
{
  std::vector<MatchOutcome> matches;
  header.seeds.clear();
  for(const std::filesystem::path& folder : matchFolders)
  {
    matches.push_back(readMatchOutcome(folder / "match.json"));
    timing.matches.push_back(readJsonFile(folder / "timing.json").get<MatchTiming>());
    header.seeds.push_back(matches.back().seed);
  }
  if(!matches.empty())
    header.location = matches.front().location;
  timing.meanRealTimeFactor = meanRealTimeFactor(timing.matches);
  return {makeReport(header, std::move(matches), parameters), timing};
}

void writeReport(const ScenarioReport& report, const std::filesystem::path& folder)
{
  writeJsonFile(folder / "report.json", report.report);
  writeJsonFile(folder / "timing.json", report.timing);
  writeTextFile(folder / "report.md", reportMarkdown(report.report, report.timing));
  writeReportHtml(report.report, folder);
}

void writeComparison(const Comparison& comparison, const std::filesystem::path& folder)
{
  writeJsonFile(folder / "compare.json", comparison);
  writeTextFile(folder / "compare.md", comparisonMarkdown(comparison));
  writeComparisonHtml(comparison, folder);
}

void writeTextFile(const std::filesystem::path& file, const std::string& text)
{
  if(file.has_parent_path())
    std::filesystem::create_directories(file.parent_path());
  std::ofstream out(file, std::ios::binary);
  out << text;
  if(!out)
    throw std::runtime_error(file.string() + ": cannot be written");
}

void writeJsonFile(const std::filesystem::path& file, const nlohmann::json& json)
{
  writeTextFile(file, json.dump(2) + "\n");
}
} // namespace tessera
