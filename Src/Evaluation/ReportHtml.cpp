#include "Evaluation/ReportHtml.h"

#include "Evaluation/DebugDrawing.h"
#include "Evaluation/ReportText.h"
#include "Evaluation/ViewerAssets.h"
#include "Evaluation/ViewerData.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace tessera
{
namespace
{
nlohmann::json tableJson(const std::string& title, const TextTable& table)
{
  return {{"title", title}, {"head", table.head}, {"rows", table.rows}};
}

nlohmann::json scenarioJson(const ViewerScenario& scenario)
{
  return {{"name", scenario.name}, {"matches", scenario.matches}, {"missing", scenario.missing}};
}

nlohmann::json binColours()
{
  nlohmann::json colours = nlohmann::json::array();
  for(std::size_t bin = 0; bin < ColourHistogram::numberOfBins; ++bin)
  {
    const cv::Scalar c = histogramBinColour(bin);
    colours.push_back(cssColour(c[0], c[1], c[2]));
  }
  return colours;
}

std::string seedList(const std::vector<std::uint32_t>& seeds)
{
  return nlohmann::json(seeds).dump();
}

/** `json` as the text of a <script> element: '<' escaped, so that nothing in it can end the element. */
std::string scriptText(const nlohmann::json& json)
{
  const std::string dumped = json.dump();
  std::string text;
  text.reserve(dumped.size());
  for(char c : dumped)
    if(c == '<')
      text += "\\u003c";
    else
      text += c;
  return text;
}

/**
 * The data as elements of JSON text that join to one document, each at most `chunk` bytes (cut
 * between UTF-8 characters): Chromium parses a single element of megabytes several times slower.
 */
std::string dataElements(const nlohmann::json& data, std::size_t chunk = 65536)
{
  const std::string text = scriptText(data);
  std::string elements;
  for(std::size_t at = 0; at < text.size();)
  {
    std::size_t end = std::min(text.size(), at + chunk);
    while(end < text.size() && end > at + 1 && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80)
      --end; // not inside a character
    elements += "<script type=\"application/json\" class=\"tessera-data\">" + text.substr(at, end - at) + "</script>\n";
    at = end;
  }
  return elements;
}

void replace(std::string& page, const std::string& marker, const std::string& text)
{
  const std::size_t at = page.find(marker);
  if(at == std::string::npos)
    throw std::logic_error("viewer.html has no " + marker);
  page.replace(at, marker.size(), text);
}
} // namespace

nlohmann::json reportPageData(const Report& report, const ViewerScenario& scenario)
{
  const ReportHeader& h = report.header;
  nlohmann::json tables = {tableJson("Summary (mean ± sd [min, max] over the matches)", headlineTable(report))};
  for(const MatchOutcome& m : report.matches)
    tables.push_back(tableJson("Seed " + std::to_string(m.seed) + ": " + std::to_string(m.score[0]) + " : " +
                                   std::to_string(m.score[1]) + " (own goals " + std::to_string(m.ownGoals[0]) + " / " +
                                   std::to_string(m.ownGoals[1]) + ")",
                               matchTable(m)));
  std::ostringstream subtitle;
  subtitle << report.matches.size() << (report.matches.size() == 1 ? " match" : " matches") << " of " << h.duration
           << " simulated s, seeds " << seedList(h.seeds) << ", " << h.playersPerTeam
           << (h.playersPerTeam == 1 ? " robot" : " robots") << " a team, robot configuration " << h.robot
           << ", location " << h.location;
  return {{"title", "simmatch: " + h.scene + ", scenario " + h.scenario},
          {"subtitle", subtitle.str()},
          {"binColours", binColours()},
          {"tables", tables},
          {"scenarios", {scenarioJson(scenario)}},
          {"report", report}};
}

nlohmann::json comparisonPageData(const Comparison& comparison, const std::vector<ViewerScenario>& scenarios)
{
  nlohmann::json tables = nlohmann::json::array(), viewed = nlohmann::json::array();
  const std::vector<SummaryGroup>& groups = summaryGroups();
  for(const SummaryGroup* g : {&groups[2], &groups[0], &groups[1]}) // all robots first, as compare.md
    tables.push_back(
        tableJson(std::string(g->name) + " (mean ± sd [min, max] over the matches)", comparisonTable(comparison, *g)));
  for(const ViewerScenario& s : scenarios)
    viewed.push_back(scenarioJson(s));
  return {{"title", "simmatch: comparison on " + comparison.scene},
          {"subtitle", "scenarios side by side on the same seeds " + seedList(comparison.seeds)},
          {"binColours", binColours()},
          {"tables", tables},
          {"scenarios", viewed},
          {"comparison", comparison}};
}

std::string viewerPage(const nlohmann::json& data)
{
  std::string page, styles, scripts;
  for(const ViewerAsset& asset : viewerAssets())
  {
    const std::string name(asset.name);
    if(name == "viewer.html")
      page = asset.text;
    else if(name.ends_with(".css"))
      styles += "<style>\n" + std::string(asset.text) + "\n</style>\n";
    else if(name.ends_with(".js"))
      scripts += "<script>\n" + std::string(asset.text) + "\n</script>\n";
  }
  replace(page, "<!-- tessera:styles -->", styles);
  replace(page, "<!-- tessera:data -->", dataElements(data));
  replace(page, "<!-- tessera:scripts -->", scripts);
  return page;
}

ViewerScenario readViewerScenario(const std::string& name, const std::vector<std::uint32_t>& seeds,
                                  const std::filesystem::path& folder)
{
  ViewerScenario scenario{name, {}, {}};
  for(std::uint32_t seed : seeds)
  {
    const std::string match = "match-" + std::to_string(seed);
    std::ifstream in(folder / match / "viewer.json");
    if(!in)
    {
      scenario.missing.push_back(match);
      continue;
    }
    scenario.matches.push_back(nlohmann::json::parse(in));
  }
  return scenario;
}

void writeReportHtml(const Report& report, const std::filesystem::path& folder)
{
  const ViewerScenario scenario = readViewerScenario(report.header.scenario, report.header.seeds, folder);
  writeTextFile(folder / "report.html", viewerPage(reportPageData(report, scenario)));
}

void writeComparisonHtml(const Comparison& comparison, const std::filesystem::path& folder)
{
  std::vector<ViewerScenario> scenarios;
  for(const std::string& name : comparison.scenarios)
    scenarios.push_back(readViewerScenario(name, comparison.seeds, folder / name));
  writeTextFile(folder / "compare.html", viewerPage(comparisonPageData(comparison, scenarios)));
}
} // namespace tessera
