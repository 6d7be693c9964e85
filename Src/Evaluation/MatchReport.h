// What simmatch writes: per match a JSON of every number (deterministic: same seed, same
// file), its wall-clock timing apart, the tracks as CSV and three plots (the field with true
// and estimated trajectories; orientation error and side confidence over time with falls,
// penalties, goals and backdrop changes marked; a camera frame with its tiles and their
// histograms beside the learned ones). Over matches: report.json, report.md, timing.json,
// and for several scenarios a side-by-side comparison (mean and spread over the seeds).
#pragma once

#include "Evaluation/Match.h"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace tessera
{
/** Every deterministic number of one match (no wall-clock time). */
nlohmann::json matchJson(const MatchResult& match, const StatisticsParameters& parameters);
/** Its wall-clock numbers: wallTime, simulatedTime, realTimeFactor, frames, robots. */
nlohmann::json matchTiming(const MatchResult& match);
/** Mean realTimeFactor over timing["matches"] (each a matchTiming()); NaN without matches. */
double meanRealTimeFactor(const nlohmann::json& timing);

/** Plots and tracks of one match into `directory`: field.png, timeline.png, camera.png (if a snapshot exists), tracks.csv. */
void writeMatchPlots(const MatchResult& match, const StatisticsParameters& parameters, const std::filesystem::path& directory);

/**
 * The report over matches (matchJson's, in seed order) as report.json's contents:
 * `header` (scene, scenario, options) plus definitions, the matches and a summary with
 * mean, standard deviation, minimum and maximum over the matches of each headline number.
 */
nlohmann::json reportJson(const nlohmann::json& header, const std::vector<nlohmann::json>& matches,
                          const StatisticsParameters& parameters);
/** report.md: the summary and per-match tables, definitions, timing and the plots' files. */
std::string reportMarkdown(const nlohmann::json& report, const nlohmann::json& timing);
/** The headline table (one row a team, mean over matches) as aligned text for a terminal. */
std::string summaryTable(const nlohmann::json& report);

/** Side by side: for each headline number and team, each scenario's mean, spread and range. */
nlohmann::json comparisonJson(const std::vector<std::string>& scenarios, const std::vector<nlohmann::json>& reports);
std::string comparisonMarkdown(const nlohmann::json& comparison);

/** Writes text or JSON (2-space indented, newline at the end) to a file; throws on failure. */
void writeTextFile(const std::filesystem::path& file, const std::string& text);
void writeJsonFile(const std::filesystem::path& file, const nlohmann::json& json);
} // namespace tessera
