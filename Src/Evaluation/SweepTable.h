// A sweep's results side by side (sweep.md, sweep.json in the sweep's folder): a row a setting
// of the parameters, a column a scene (and scenario), each cell the metric's mean, standard
// deviation and number of matches; then the setting's spread over all its scenes' matches
// together, and the best setting by that pooled mean, with the scenes where another setting did
// better named, since a setting that helps one venue and hurts another is no improvement.
#pragma once

#include "Evaluation/MatchReport.h"
#include "Evaluation/Sweep.h"

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace tessera
{
struct SweepRow
{
  std::map<std::string, nlohmann::json> setting;
  std::vector<Spread> cells; // one a column
  Spread pooled;             // over the matches of all columns
  int failed = 0, missing = 0;
};

struct SweepColumn
{
  std::string scene, scenario;
};

struct SweepTable
{
  std::string metric, better;
  std::vector<SweepColumn> columns;
  std::vector<SweepRow> rows;
  int best = -1;                      // row with the best pooled mean (-1: none has a value)
  std::vector<std::string> disagrees; // columns (scene / scenario) whose own best is another row
};

/** The table of `plan`'s points from their merged reports (points/<k>/[<scenario>/]report.json). */
SweepTable sweepTable(const SweepPlan& plan);

/** The metric's value in a match: group.headline as in report.json's summary. */
double metricOf(const MatchOutcome& match, const std::string& metric);

/** Picks the best row by pooled mean and the columns that disagree (rows' cells and pooled spreads must be set). */
void chooseBest(SweepTable& table);

nlohmann::json toJson(const SweepTable& table);
std::string sweepMarkdown(const SweepTable& table, const std::string& name);
} // namespace tessera
