#include "Evaluation/ReportText.h"

#include "Libs/Math/Angle.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace tessera
{
namespace
{
std::string fixed(double value, int decimals)
{
  std::ostringstream s;
  s << std::fixed << std::setprecision(decimals) << value;
  return s.str();
}

std::size_t displayWidth(const std::string& s)
{
  std::size_t n = 0;
  for(unsigned char c : s)
    n += (c & 0xC0) != 0x80 ? 1 : 0; // count UTF-8 code points
  return n;
}

std::string verdict(bool known, bool met)
{
  return !known ? "–" : met ? "met" : "missed";
}

const char* kindName(DisturbanceType kind)
{
  switch(kind)
  {
  case DisturbanceType::fall:
    return "falls";
  case DisturbanceType::penalty:
    return "penalties";
  case DisturbanceType::placement:
    return "placements";
  case DisturbanceType::mirrorKidnap:
    return "mirror kidnaps";
  case DisturbanceType::restart:
    return "restarts";
  default:
    return "turned get-ups";
  }
}

/** The rows of a kind of disturbance that happened: events, recovered within 5/10/30 s (pooled, and the spread over
 * matches of 10 s), median and p90 time to recovery. */
std::vector<std::vector<std::string>> kindRows(const AmbiguitySummary& a)
{
  std::vector<std::vector<std::string>> rows;
  for(const KindSummary& k : a.kinds)
    if(k.pooled.events > 0)
    {
      const KindRecovery& p = k.pooled;
      rows.push_back({kindName(p.kind), std::to_string(p.events) + " (" + std::to_string(p.judged[1]) + " judged)",
                      format(p.within5, Headline::share), format(p.within10, Headline::share),
                      format(k.within10, Headline::share), format(p.within30, Headline::share),
                      format(p.timeMedian, Headline::seconds), format(p.timeP90, Headline::seconds)});
    }
  return rows;
}

const std::vector<std::string> kindHead = {
    "", "events", "within 5 s", "within 10 s", "10 s by match", "within 30 s", "median", "p90"};

/** `title`: what the heading starts with. */
std::string ambiguitySection(const AmbiguitySummary& a, const std::string& title)
{
  std::ostringstream md;
  md << "## " << title << " (all robots, " << a.matches << " match" << (a.matches == 1 ? "" : "es")
     << " with ambiguity events)\n\n"
     << "Recovered to the correct side within 5, 10 and 30 s: shares of all matches' events judged for that time "
        "together (10 s by match: mean ± sd over the matches; judged: those judged for 10 s); median and p90 time "
        "to recovery of the recovered ones.\n\n"
     << markdownTable(kindHead, kindRows(a)) << "\n"
     << markdownTable({"", "mean ± sd over matches"},
                      {{"wrong flips", format(a.wrongFlips, Headline::count, true)},
                       {"flipped share of playing time", format(a.flippedShare, Headline::share, true)},
                       {"own goals by flipped robots", format(a.ownGoalsWhileFlipped, Headline::count, true)},
                       {"longest flipped stretch (s)", format(a.longestFlipped, Headline::seconds, true)}})
     << "\n";
  return md.str();
}

/** The project's targets, judged on the means over the matches of all robots. */
std::string targets(const Report& report, const ReportTiming& timing)
{
  const HeadlineSpreads& all = report.summary.all;
  const double correct = all.correctShare.mean, ownGoals = all.ownGoals.mean, recovery = all.recoveryRate.mean;
  const double ownGoalsWhileFlipped = all.ownGoalsWhileFlipped.mean;
  const double rtf = meanRealTimeFactor(timing.matches);
  const int perTeam = report.header.playersPerTeam;
  const double rtfTarget = perTeam <= 1 ? 3.0 : perTeam >= 4 ? 1.0 : std::numeric_limits<double>::quiet_NaN();
  return "## Targets (all robots, mean over the matches)\n\n" +
         markdownTable(
             {"target", "measured", ""},
             {{"correct playing direction >= 99 % of playing time", format(correct, Headline::share),
               verdict(std::isfinite(correct), correct >= 0.99)},
              {"no own goals", format(ownGoals, Headline::count), verdict(std::isfinite(ownGoals), ownGoals == 0.0)},
              {"(of which by a robot with a flipped estimate)", format(ownGoalsWhileFlipped, Headline::count),
               verdict(std::isfinite(ownGoalsWhileFlipped), ownGoalsWhileFlipped == 0.0)},
              {"recovery to the correct side after >= 99 % of falls and penalties", format(recovery, Headline::share),
               verdict(std::isfinite(recovery), recovery >= 0.99)},
              {perTeam <= 1   ? "real-time factor >= 3x (1 robot a team, upper camera at 30 Hz)"
               : perTeam >= 4 ? "real-time factor >= 1x (4 robots a team, upper camera at 30 Hz)"
                              : "real-time factor (no target for this team size)",
               std::isfinite(rtf) ? fixed(rtf, 2) + "x" : "–",
               verdict(std::isfinite(rtf) && std::isfinite(rtfTarget), rtf >= rtfTarget)}}) +
         "\nThe real-time factor is wall-clock and depends on what else runs on the machine; timing.json also has "
         "simulated seconds per CPU second.\n\n";
}

/** A row of a match's table: a robot's or a team's statistics. */
std::vector<std::string> matchRow(const std::string& name, const DirectionStatistics& s)
{
  return {name,
          format(s.correctShare, Headline::share),
          format(s.flippedShare, Headline::share),
          format(s.positionError.median, Headline::metres),
          format(s.positionError.p95, Headline::metres),
          format(s.orientationError.median, Headline::radians),
          format(s.compassPeakError.median, Headline::radians),
          format(s.compassRejectsMirror, Headline::share),
          format(s.recoveryRate, Headline::share),
          format(s.recoveryTime.median, Headline::seconds),
          format(s.falls, Headline::count),
          format(s.penalties, Headline::count),
          std::to_string(s.recovered) + "/" + std::to_string(s.recovered + s.notRecovered) + " (+" +
              std::to_string(s.interrupted) + ")"};
}

} // namespace

std::string eventText(const RefereeEvent& e)
{
  if(e.type == RefereeEventType::phase || e.type == RefereeEventType::ballOut)
    return "";
  std::string text = fixed(e.time, 1) + " s " + nlohmann::json(e.type).get<std::string>();
  if(e.type == RefereeEventType::goal)
  {
    // Whom it counts for and who touched it last: of an own goal, they are different teams.
    // (Match files written before goals named the credited team gave it as the toucher's.)
    const bool own = e.what == RefereeDetail::ownGoal, older = e.credited == 0;
    const int toucherTeam = older && own ? 3 - e.team : e.team;
    text += " for team " + std::to_string(older ? e.team : e.credited) + " (" +
            (own           ? "own goal, "
             : e.deflected ? "deflected in, "
                           : "");
    if(e.number <= 0)
      return text + "untouched since the restart)";
    text += "last touched by team " + std::to_string(toucherTeam) + " #" + std::to_string(e.number) + ")";
    if(e.touched >= 0.0)
      text += (e.kicked ? " kicked " : " by contact ") + fixed(e.time - e.touched, 1) + " s before";
    return text;
  }
  if(e.number > 0)
    text += " team " + std::to_string(e.team) + " #" + std::to_string(e.number);
  else if(e.team > 0)
    text += " for team " + std::to_string(e.team);
  return text + " (" + detailText(e) + ")";
}

namespace
{
std::string matchSection(const MatchOutcome& m)
{
  std::ostringstream md;
  md << "### Seed " << m.seed << ": " << m.score[0] << " : " << m.score[1] << " (own goals " << m.ownGoals[0] << " / "
     << m.ownGoals[1] << ")\n\n";
  md << markdownTable(matchTable(m)) << "\n";
  md << "Events:";
  int shown = 0;
  for(const RefereeEvent& e : m.events)
    if(const std::string text = eventText(e); !text.empty())
      md << (shown++ ? "; " : " ") << text;
  md << (shown ? "" : " none") << ".\n\n";
  const std::string folder = "match-" + std::to_string(m.seed);
  md << "Plots: [field](" << folder << "/field.png), [timeline](" << folder << "/timeline.png), [camera](" << folder
     << "/camera.png); tracks: [" << folder << "/tracks.csv](" << folder << "/tracks.csv).\n\n";
  return md.str();
}

std::string timingSection(const ReportTiming& timing)
{
  std::ostringstream md;
  md << "## Timing (wall clock; not part of report.json, see timing.json)\n\n";
  std::vector<std::vector<std::string>> rows;
  for(const MatchTiming& m : timing.matches)
    rows.push_back({std::to_string(m.seed), std::to_string(m.robots), std::to_string(m.threads),
                    fixed(m.wallTime, 1) + " s", fixed(m.realTimeFactor, 2) + "x",
                    fixed(m.realTimeFactorPerCpuSecond, 2) + "x",
                    fixed(m.wallTimeIn.rendering, 1) + " / " + fixed(m.wallTimeIn.cycles, 1) + " / " +
                        fixed(m.wallTimeIn.physicsAndReferee, 1) + " s"});
  md << markdownTable({"seed", "robots", "threads", "wall time", "real-time factor", "simulated s per CPU s",
                       "rendering / cycles / physics"},
                      rows)
     << "\nEach frame the physics and the referee run on one thread, then the robots render and run their cycles "
        "side by side on the match's threads. Rendering and cycles are each robot's wall time in the thread that ran "
        "it, summed over the robots: with several threads they add up to more than the wall time of the robots' "
        "part (robotsWallTime in timing.json). Physics is wall time.\n\n";
  // Module times of the first match: they hardly vary between matches of one scenario.
  if(!timing.matches.empty() && !timing.matches[0].moduleTimes.empty())
  {
    std::vector<std::vector<std::string>> modules;
    double total = 0.0;
    for(const ModuleTiming& m : timing.matches[0].moduleTimes)
    {
      modules.push_back({m.module, fixed(m.millisecondsPerFrame, 3)});
      total += m.millisecondsPerFrame;
    }
    modules.push_back({"all modules", fixed(total, 3)});
    md << "A robot's cycle, seed " << timing.matches[0].seed
       << " (wall time in the robot's thread, in execution order):\n\n"
       << markdownTable({"module", "ms a frame"}, modules) << "\n";
  }
  if(timing.jobs > 0)
    md << "Matches ran in " << timing.jobs << (timing.jobs == 1 ? " process" : " parallel processes") << " of "
       << timing.threadsPerMatch << (timing.threadsPerMatch == 1 ? " thread" : " threads") << " on " << timing.cores
       << " cores; all of them took " << fixed(timing.totalWallTime, 1) << " s.\n\n";
  return md.str();
}
} // namespace

TextTable headlineTable(const Report& report)
{
  TextTable table{{"", "team 1", "team 2", "all robots"}, {}};
  for(const Headline& headline : headlines())
  {
    std::vector<std::string> row = {headline.label};
    for(const SummaryGroup& g : summaryGroups())
      row.push_back(format(report.summary.*g.spreads.*headline.spread, headline.unit, true));
    table.rows.push_back(row);
  }
  return table;
}

TextTable matchTable(const MatchOutcome& m)
{
  TextTable table{{"", "correct", "flipped", "pos. median", "pos. p95", "orient. median", "compass median",
                   "compass rejects mirror", "recovered", "recovery median", "falls", "penalties",
                   "recovered/judged (+interrupted)"},
                  {}};
  for(const TeamOutcome& t : m.teams)
    table.rows.push_back(matchRow("team " + std::to_string(t.team), t.statistics));
  for(const RobotOutcome& r : m.robots)
    table.rows.push_back(
        matchRow("  #" + std::to_string(r.number) + " (team " + std::to_string(r.team) + ")", r.statistics));
  return table;
}

TextTable comparisonTable(const Comparison& comparison, const SummaryGroup& group)
{
  TextTable table{{""}, {}};
  table.head.insert(table.head.end(), comparison.scenarios.begin(), comparison.scenarios.end());
  for(const Headline& h : headlines())
  {
    std::vector<std::string> row = {h.label};
    for(const ReportSummary& summary : comparison.summaries)
      row.push_back(format(summary.*group.spreads.*h.spread, h.unit, true));
    table.rows.push_back(row);
  }
  return table;
}

std::string format(double value, Headline::Unit unit)
{
  if(!std::isfinite(value))
    return "–";
  std::ostringstream s;
  s << std::fixed;
  switch(unit)
  {
  case Headline::share:
    s << std::setprecision(1) << 100.0 * value << " %";
    break;
  case Headline::metres:
    s << std::setprecision(3) << value << " m";
    break;
  case Headline::radians:
    s << std::setprecision(1) << value * 180.0 / pi << "°";
    break;
  case Headline::seconds:
    s << std::setprecision(1) << value << " s";
    break;
  default:
    s << std::setprecision(value == std::floor(value) ? 0 : 2) << value;
    break;
  }
  return s.str();
}

std::string format(const Spread& spread, Headline::Unit unit, bool range)
{
  if(spread.n == 0)
    return "–";
  std::string text = format(spread.mean, unit);
  if(spread.n > 1)
    text += " ± " + format(spread.sd, unit);
  if(range && spread.n > 1)
    text += " [" + format(spread.min, unit) + ", " + format(spread.max, unit) + "]";
  return text;
}

std::string markdownTable(const std::vector<std::string>& head, const std::vector<std::vector<std::string>>& rows)
{
  std::string out = "|";
  for(const std::string& h : head)
    out += " " + h + " |";
  out += "\n|";
  for(std::size_t i = 0; i < head.size(); ++i)
    out += i == 0 ? "---|" : "--:|";
  out += "\n";
  for(const auto& row : rows)
  {
    out += "|";
    for(const std::string& cell : row)
      out += " " + cell + " |";
    out += "\n";
  }
  return out;
}

std::string markdownTable(const TextTable& table)
{
  return markdownTable(table.head, table.rows);
}

std::string alignedTable(const std::vector<std::string>& head, const std::vector<std::vector<std::string>>& rows)
{
  std::vector<std::size_t> width(head.size(), 0);
  for(std::size_t c = 0; c < head.size(); ++c)
  {
    width[c] = displayWidth(head[c]);
    for(const auto& row : rows)
      width[c] = std::max(width[c], displayWidth(row[c]));
  }
  auto line = [&](const std::vector<std::string>& cells)
  {
    std::string out;
    for(std::size_t c = 0; c < cells.size(); ++c)
    {
      const std::string pad(width[c] - displayWidth(cells[c]), ' ');
      out += c == 0 ? cells[c] + pad : "  " + pad + cells[c];
    }
    return out + "\n";
  };
  std::string out = line(head);
  std::size_t total = 0;
  for(std::size_t w : width)
    total += w + 2;
  out += std::string(total - 2, '-') + "\n";
  for(const auto& row : rows)
    out += line(row);
  return out;
}

std::string reportMarkdown(const Report& report, const ReportTiming& timing)
{
  const ReportHeader& h = report.header;
  std::ostringstream md;
  const std::size_t matches = report.matches.size();
  md << "# simmatch: " << h.scene << ", scenario " << h.scenario << "\n\n";
  md << matches << " match" << (matches == 1 ? "" : "es") << " of " << h.duration << " simulated s, seeds "
     << nlohmann::json(h.seeds).dump() << ", " << h.playersPerTeam << (h.playersPerTeam == 1 ? " robot" : " robots")
     << " a team, robot configuration " << h.robot << ", location " << h.location << ".\n\n";

  md << "## Summary (mean ± standard deviation over matches)\n\n";
  md << markdownTable(headlineTable(report)) << "\n";
  md << targets(report, timing);
  if(report.ambiguity)
    md << ambiguitySection(*report.ambiguity, "By kind of disturbance");

  md << "## Matches\n\n";
  for(const MatchOutcome& m : report.matches)
    md << matchSection(m);
  md << timingSection(timing);

  md << "## Definitions\n\n";
  for(const auto& [key, text] : report.definitions)
    md << "- **" << key << "**: " << text << "\n";
  if(!report.matches.empty())
    md << "\nRules of the matches (scene's `match` section, after the command line): `"
       << rulesJson(report.matches[0].rules).dump() << "`\n";
  return md.str();
}

std::string summaryTable(const Report& report)
{
  static const char* const keys[] = {"correctShare",
                                     "positionErrorMedian",
                                     "orientationErrorMedian",
                                     "compassPeakErrorMedian",
                                     "compassRejectsMirror",
                                     "recoveryRate",
                                     "goals",
                                     "ownGoals",
                                     "ownGoalsWhileFlipped"};
  std::vector<const Headline*> shown;
  for(const char* key : keys)
    for(const Headline& h : headlines())
      if(std::string(key) == h.key)
        shown.push_back(&h);
  std::vector<std::string> head = {""};
  for(const Headline* h : shown)
    head.push_back(h->label);
  std::vector<std::vector<std::string>> rows;
  for(const SummaryGroup& g : summaryGroups())
  {
    std::vector<std::string> row = {g.name};
    for(const Headline* h : shown)
      row.push_back(format(report.summary.*g.spreads.*h->spread, h->unit));
    rows.push_back(row);
  }
  return alignedTable(head, rows);
}

std::string runSummary(const ScenarioReport& r)
{
  const ReportHeader& h = r.report.header;
  const std::size_t matches = r.report.matches.size();
  std::ostringstream out;
  out << "simmatch: " << h.scene << ", scenario " << h.scenario << ", " << matches << " match"
      << (matches == 1 ? "" : "es") << " of " << h.duration << " s, " << h.playersPerTeam
      << (h.playersPerTeam == 1 ? " robot" : " robots") << " a team, real-time factor "
      << fixed(r.timing.meanRealTimeFactor, 2) << "x\n"
      << summaryTable(r.report);
  return out.str();
}

std::string comparisonMarkdown(const Comparison& comparison)
{
  std::ostringstream md;
  md << "# Comparison on " << comparison.scene << ", seeds " << nlohmann::json(comparison.seeds).dump()
     << "\n\nMean ± standard deviation [min, max] over the matches; each scenario ran on the same seeds.\n\n";
  const std::vector<SummaryGroup>& groups = summaryGroups();
  for(const SummaryGroup* g : {&groups[2], &groups[0], &groups[1]}) // all robots first
  {
    md << "## " << g->name << "\n\n" << markdownTable(comparisonTable(comparison, *g)) << "\n";
  }
  for(std::size_t k = 0; k < comparison.scenarios.size() && k < comparison.ambiguity.size(); ++k)
    if(comparison.ambiguity[k])
      md << ambiguitySection(*comparison.ambiguity[k], comparison.scenarios[k] + ": by kind of disturbance");
  return md.str();
}
} // namespace tessera
