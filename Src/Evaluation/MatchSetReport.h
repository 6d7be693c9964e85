// The reports over a match set (MatchSet.h) from whatever of its matches exist: in the folder
// of the run that played them, or in the folders of several shards (simmatch --merge). A match
// is done when its folder has match.json and no error.txt, failed when it has error.txt, and
// missing when no folder has it; the report is over the done ones and lists the others.
#pragma once

#include "Evaluation/MatchReport.h"
#include "Evaluation/MatchSet.h"

#include <filesystem>
#include <string>
#include <vector>

namespace tessera
{
/** Where each match of a set stands. */
struct CollectedMatch
{
  PlannedMatch match;
  enum State
  {
    done,
    failed,
    missing
  } state = missing;
  std::filesystem::path folder; // the match's folder (done or failed), in one of the runs' folders
  std::string error;            // error.txt's first line, for a failed match
};

/** Every match of `set`, looked up in `runFolders` in their order (the first that has it wins). */
std::vector<CollectedMatch> collectMatches(const MatchSet& set, const std::vector<std::filesystem::path>& runFolders);

/** Is a match done in `runFolder` (so that --resume keeps it)? */
bool matchDone(const std::filesystem::path& runFolder, const PlannedMatch& match);

/** How the reports' matches ran (their timing.json beyond each match's own). */
struct SetTiming
{
  int jobs = 0; // 0: not known (merged from several runs)
  int threadsPerMatch = 1;
  int cores = 0;
  double totalWallTime = 0.0; // s
};

/**
 * Writes the reports of `set` into `out` (report.json, timing.json, report.md, report.html; a
 * folder a scenario and compare.* with `set.compare`) over the done matches of `collected`, and
 * returns the reports in the order of the set's scenarios. Done matches whose folder is not in
 * `out` are copied there first, so that the report's links and viewer find them. The run summary
 * and where the reports are go to `summary`.
 */
std::vector<Report> writeSetReports(const MatchSet& set, const std::vector<CollectedMatch>& collected,
                                    const std::filesystem::path& out, const SetTiming& timing, std::ostream& summary);
} // namespace tessera
