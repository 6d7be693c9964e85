// Matches played side by side, each in a process of its own (a World, every robot's Cycle, a
// Renderer with its OSMesa context for each of its threads), up to a number at a time. A match
// process writes its files into its folder and exits; while it runs it tells the parent how far
// it is through shared memory, and the parent draws a progress bar when stderr is a terminal,
// or else writes a plain line every few seconds (a batch job's log). A match writes into
// <folder>.partial and renames it to its folder at the end, so that a folder with match.json
// holds a whole match (--resume keeps those) and a failed one holds error.txt.
#pragma once

#include "Evaluation/Match.h"

#include <filesystem>
#include <vector>

namespace tessera
{
struct PoolMatch
{
  MatchSetup setup;                // its progress callback is the pool's
  std::filesystem::path directory; // match.json, timing.json, plots, tracks, viewer.json; error.txt if it fails
  bool log = false;                // a log per robot in directory/logs
  bool mcap = false;               // also match.mcap (MatchMcap.h)
};

struct PoolRun
{
  bool succeeded = true; // every match process exited with 0
  double wallTime = 0.0; // s, all of them
};

/**
 * Plays `matches` with at most `processes` at a time. `duration` is what each is to simulate
 * (s), for the progress until it starts. A failed match is reported on stderr when its
 * process ends, with the message from its error.txt. Without a terminal, a progress line goes
 * to stderr every `progressInterval` s.
 */
PoolRun playMatches(const std::vector<PoolMatch>& matches, int processes, double duration,
                    double progressInterval = 5.0);
} // namespace tessera
