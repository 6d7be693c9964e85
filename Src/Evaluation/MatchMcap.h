// A played match as one MCAP timeline for Foxglove or Lichtblick (match-<seed>/match.mcap),
// everything in the frame "field" (the global frame: team 1's field frame):
//   /field                 foxglove.SceneUpdate: the field lines and goals (sent once a second,
//                          so that a seek shows them at once)
//   /scene                 foxglove.SceneUpdate a frame: every robot's true pose (solid arrow
//                          in its team's colour), its estimate (pale; magenta when flipped), the ball
//   /team<T>-<N>/truth     foxglove.PoseInFrame, /team<T>-<N>/estimate (while valid)
//   /team<T>-<N>/state     JSON: what the statistics see each frame (phase, flipped, errors, compass)
//   /ball                  foxglove.PoseInFrame
//   /referee               foxglove.Log, one a referee event; /referee/events the events as JSON
//   /team<T>-<N>/<Representation>  what each robot logged, if the match was logged (McapExport.h;
//                          camera images as JPEG foxglove.CompressedImage), its poses in the
//                          frame "team<T>/field"
//   /tf                    foxglove.FrameTransform: where team 1's and team 2's field frames are in
//                          "field" (team 2's turned by pi), once a second
#pragma once

#include "Evaluation/Match.h"

#include <filesystem>

namespace tessera
{
/** Writes `match` to `file`; with `logDirectory`, also the logs in it (team<T>-<N>.log). */
void writeMatchMcap(const MatchResult& match, const StatisticsParameters& parameters, const std::filesystem::path& file,
                    const std::filesystem::path& logDirectory = {});
} // namespace tessera
