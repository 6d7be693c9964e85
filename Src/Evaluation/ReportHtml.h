// report.html and compare.html: the match viewer (Src/Evaluation/Viewer), one self-contained
// file a report that needs no network or server. Its data is one JSON document, embedded as
// <script type="application/json" class="tessera-data"> elements whose texts join to it:
//   title, subtitle, binColours (a CSS colour a histogram bin), tables [{title, head, rows}]
//   (report.md's tables as text), scenarios [{name, matches: [viewer data (ViewerData.h)],
//   missing: [match folders without viewer.json]}], and the report's JSON (report.json's
//   content) or the comparison's (compare.json's).
#pragma once

#include "Evaluation/MatchReport.h"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace tessera
{
/** A scenario's matches as the viewer shows them. */
struct ViewerScenario
{
  std::string name;
  std::vector<nlohmann::json> matches; // viewer data, in seed order
  std::vector<std::string> missing;    // folders of matches without viewer data
};

/** The page's data of a scenario's report. */
nlohmann::json reportPageData(const Report& report, const ViewerScenario& scenario);
/** The page's data of a comparison, the scenarios in its order. */
nlohmann::json comparisonPageData(const Comparison& comparison, const std::vector<ViewerScenario>& scenarios);
/** The page with `data` embedded, and the viewer's style, scripts and plotting library. */
std::string viewerPage(const nlohmann::json& data);

/** The viewer data of the matches with these seeds in `folder` (its match-<seed>/viewer.json). */
ViewerScenario readViewerScenario(const std::string& name, const std::vector<std::uint32_t>& seeds,
                                  const std::filesystem::path& folder);
/** report.html into `folder`, with the matches of its match-<seed>/viewer.json. */
void writeReportHtml(const Report& report, const std::filesystem::path& folder);
/** compare.html into `folder`, with each scenario's matches from <scenario>/match-<seed>/viewer.json. */
void writeComparisonHtml(const Comparison& comparison, const std::filesystem::path& folder);
} // namespace tessera
