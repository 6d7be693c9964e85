// The reports as text for people: report.md (summary, targets, per-match tables and events,
// timing, definitions), compare.md, and the headline table for a terminal; their tables as
// cells for other formats (report.html).
#pragma once

#include "Evaluation/MatchReport.h"

#include <string>
#include <vector>

namespace tessera
{
/** A table's text: a head and rows of cells, as report.md shows them. */
struct TextTable
{
  std::vector<std::string> head;
  std::vector<std::vector<std::string>> rows;
};
/** The summary: a row a headline number, a column a group (mean ± sd [min, max] over the matches). */
TextTable headlineTable(const Report& report);
/** One match: a row a team, then a robot. */
TextTable matchTable(const MatchOutcome& match);
/** For `group`, a row a headline number, a column a scenario. */
TextTable comparisonTable(const Comparison& comparison, const SummaryGroup& group);
/** What an event says ("12.3 s goal for team 1 (...)"); "" for phases and balls out. */
std::string eventText(const RefereeEvent& event);

/** report.md: the summary and per-match tables, the targets, timing, definitions and the plots' files. */
std::string reportMarkdown(const Report& report, const ReportTiming& timing);
/** compare.md: for each group a table of the headline numbers, a column a scenario. */
std::string comparisonMarkdown(const Comparison& comparison);
/** The headline table (one row a team, mean over matches) as aligned text for a terminal. */
std::string summaryTable(const Report& report);
/** What simmatch prints for a scenario: a line of what ran, then summaryTable(). */
std::string runSummary(const ScenarioReport& report);

/** `value` in `unit` ("12.5 %", "0.031 m", "3.2°", "1.5 s", a count); "–" if it is not finite. */
std::string format(double value, Headline::Unit unit);
/** "mean ± sd" (with several matches), and with `range` " [min, max]"; "–" without values. */
std::string format(const Spread& spread, Headline::Unit unit, bool range = false);

/** A Markdown table: the first column left-aligned, the others right-aligned. */
std::string markdownTable(const std::vector<std::string>& head, const std::vector<std::vector<std::string>>& rows);
std::string markdownTable(const TextTable& table);
/** The same as plain text with aligned columns (UTF-8 aware) and a rule under the head. */
std::string alignedTable(const std::vector<std::string>& head, const std::vector<std::vector<std::string>>& rows);
} // namespace tessera
