// The pictures of one match, drawn with OpenCV: the field with true and estimated
// trajectories; orientation error and side confidence over time with falls, penalties,
// goals and backdrop changes marked; a camera frame with its tiles and their histograms
// beside the learned ones. And the tracks behind them as CSV.
#pragma once

#include "Evaluation/Match.h"

#include <filesystem>

namespace tessera
{
/** Into `directory`: field.png, timeline.png, camera.png (if the match has a snapshot), tracks.csv. */
void writeMatchPlots(const MatchResult& match, const StatisticsParameters& parameters,
                     const std::filesystem::path& directory);
} // namespace tessera
