#include "Evaluation/SweepTable.h"

#include "Framework/Config.h"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace tessera
{
namespace
{
bool betterThan(double a, double b, const std::string& better)
{
  return better == "lower" ? a < b : a > b;
}

/** Index of the best of `values` (NaN never wins), -1 if none is finite. */
int bestOf(const std::vector<double>& values, const std::string& better)
{
  int best = -1;
  for(std::size_t i = 0; i < values.size(); ++i)
    if(std::isfinite(values[i]) && (best < 0 || betterThan(values[i], values[static_cast<std::size_t>(best)], better)))
      best = static_cast<int>(i);
  return best;
}

std::string cell(const Spread& s)
{
  if(s.n == 0 || !std::isfinite(s.mean))
    return "–";
  std::ostringstream text;
  text << std::setprecision(4) << s.mean << " ± " << s.sd << " (" << s.n << ")";
  return text.str();
}

std::string settingText(const std::map<std::string, nlohmann::json>& setting)
{
  std::string text;
  for(const auto& [name, value] : setting)
    text += (text.empty() ? "" : ", ") + name + " = " + value.dump();
  return text.empty() ? "(defaults)" : text;
}
} // namespace

double metricOf(const MatchOutcome& match, const std::string& metric)
{
  const std::string group = metric.substr(0, metric.find('.')), key = metric.substr(metric.find('.') + 1);
  for(const SummaryGroup& g : summaryGroups())
    if(g.key == group)
      for(const Headline& h : headlines())
        if(h.key == key)
          return h.of(g.of(match));
  throw std::invalid_argument("metric '" + metric + "': no such <group>.<headline>");
}

void chooseBest(SweepTable& table)
{
  std::vector<double> pooled;
  for(const SweepRow& row : table.rows)
    pooled.push_back(row.pooled.n > 0 ? row.pooled.mean : std::nan(""));
  table.best = bestOf(pooled, table.better);
  table.disagrees.clear();
  for(std::size_t c = 0; c < table.columns.size() && table.best >= 0; ++c)
  {
    std::vector<double> column;
    for(const SweepRow& row : table.rows)
      column.push_back(row.cells[c].n > 0 ? row.cells[c].mean : std::nan(""));
    const int own = bestOf(column, table.better);
    // Another row that is strictly better in this column (ties are no disagreement).
    if(own >= 0 && own != table.best &&
       betterThan(column[static_cast<std::size_t>(own)], column[static_cast<std::size_t>(table.best)], table.better))
      table.disagrees.push_back(table.columns[c].scene + " / " + table.columns[c].scenario);
  }
}

SweepTable sweepTable(const SweepPlan& plan)
{
  SweepTable table;
  table.metric = plan.sweep.metric;
  table.better = plan.sweep.better;
  for(const std::string& scene : plan.sweep.scenes)
    for(const std::string& scenario : plan.sweep.scenarios)
      table.columns.push_back({scene, scenario});
  const bool compare = plan.sweep.scenarios.size() > 1;
  // Points are setting by setting, each over the scenes in order.
  const std::size_t scenes = plan.sweep.scenes.size();
  for(std::size_t first = 0; first < plan.points.size(); first += scenes)
  {
    SweepRow row;
    row.setting = plan.points[first].setting;
    std::vector<double> all;
    for(std::size_t s = 0; s < scenes; ++s)
    {
      const SweepPoint& point = plan.points[first + s];
      for(const std::string& scenario : plan.sweep.scenarios)
      {
        const std::filesystem::path folder = compare ? point.folder / scenario : point.folder;
        std::vector<double> values;
        if(std::filesystem::exists(folder / "report.json"))
        {
          const nlohmann::json report = readJsonFile(folder / "report.json");
          // Each match's own match.json (merged into the point's folder), where NaN is read back as NaN.
          for(const nlohmann::json& seed : report.at("seeds"))
            values.push_back(metricOf(
                readMatchOutcome(folder / ("match-" + std::to_string(seed.get<std::uint32_t>())) / "match.json"),
                plan.sweep.metric));
          row.failed += static_cast<int>(report.value("failedMatches", nlohmann::json::array()).size());
          row.missing += static_cast<int>(report.value("missingMatches", nlohmann::json::array()).size());
        }
        else
          row.missing += plan.sweep.seeds;
        row.cells.push_back(spread(values));
        all.insert(all.end(), values.begin(), values.end());
      }
    }
    row.pooled = spread(all);
    table.rows.push_back(row);
  }
  chooseBest(table);
  return table;
}

nlohmann::json toJson(const SweepTable& table)
{
  nlohmann::json rows = nlohmann::json::array();
  for(const SweepRow& row : table.rows)
    rows.push_back({{"setting", row.setting},
                    {"cells", row.cells},
                    {"pooled", row.pooled},
                    {"failed", row.failed},
                    {"missing", row.missing}});
  nlohmann::json columns = nlohmann::json::array();
  for(const SweepColumn& c : table.columns)
    columns.push_back({{"scene", c.scene}, {"scenario", c.scenario}});
  nlohmann::json j = {{"metric", table.metric},
                      {"better", table.better},
                      {"columns", columns},
                      {"rows", rows},
                      {"disagrees", table.disagrees}};
  j["best"] = table.best >= 0 ? nlohmann::json(table.rows[static_cast<std::size_t>(table.best)].setting)
                              : nlohmann::json(nullptr);
  return j;
}

std::string sweepMarkdown(const SweepTable& table, const std::string& name)
{
  std::ostringstream md;
  md << "# Sweep " << name << "\n\n"
     << "Metric `" << table.metric << "` (" << table.better << " is better): mean ± sd (matches) of each setting "
     << "per scene and scenario, and over all of its matches.\n\n| setting |";
  for(const SweepColumn& c : table.columns)
    md << " " << c.scene << " / " << c.scenario << " |";
  md << " all | failed | missing |\n|---|";
  for(std::size_t c = 0; c <= table.columns.size() + 2; ++c)
    md << "---|";
  md << "\n";
  for(std::size_t r = 0; r < table.rows.size(); ++r)
  {
    const SweepRow& row = table.rows[r];
    md << "| " << settingText(row.setting) << (static_cast<int>(r) == table.best ? " **(best)**" : "") << " |";
    for(const Spread& s : row.cells)
      md << " " << cell(s) << " |";
    md << " " << cell(row.pooled) << " | " << row.failed << " | " << row.missing << " |\n";
  }
  md << "\n";
  if(table.best < 0)
    md << "No setting has a value of the metric.\n";
  else
  {
    const SweepRow& best = table.rows[static_cast<std::size_t>(table.best)];
    md << "Best setting (by the mean over all its matches): " << settingText(best.setting) << ".\n";
    int ties = 0;
    for(const SweepRow& row : table.rows)
      ties += &row != &best && row.pooled.n > 0 && row.pooled.mean == best.pooled.mean ? 1 : 0;
    if(ties > 0)
      md << ties << " other setting(s) have the same mean: these matches do not tell them apart.\n";
    if(!table.disagrees.empty())
    {
      md << "Another setting is better in:";
      for(const std::string& d : table.disagrees)
        md << " " << d << ";";
      md << " the best is not best everywhere.\n";
    }
  }
  return md.str();
}
} // namespace tessera
