// The reports as text for people: report.md (summary, targets, per-match tables and events,
// timing, definitions), compare.md, and the headline table for a terminal.
#pragma once

#include "Evaluation/MatchReport.h"

#include <string>
#include <vector>

namespace tessera
{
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
/** The same as plain text with aligned columns (UTF-8 aware) and a rule under the head. */
std::string alignedTable(const std::vector<std::string>& head, const std::vector<std::vector<std::string>>& rows);
} // namespace tessera
