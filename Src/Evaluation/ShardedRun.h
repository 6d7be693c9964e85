// The parts of a simmatch run that make it splittable: the effective parameters a set records,
// --resume's check that a folder holds matches of the same set, and --merge of the folders of
// several runs (shards) into one report.
#pragma once

#include "Evaluation/MatchSet.h"
#include "Framework/ParameterChanges.h"

#include <filesystem>
#include <ostream>
#include <vector>

namespace tessera
{
/**
 * Each scenario's effective parameters that differ from the defaults (EffectiveParameters.h),
 * with `changes` applied, for `set.location`. A changed module that no scenario's modules.json
 * names is an error (the change would do nothing).
 */
std::map<std::string, nlohmann::json> scenarioParameters(const MatchSet& set, const ParameterChanges& changes);

/**
 * For --resume into `folder`: nothing if it has no run.json yet; an error naming the file and
 * what differs if its set or shard is not `run`'s.
 */
void checkResumable(const RunFile& run, const std::filesystem::path& folder);

/**
 * simmatch --merge: the reports over the matches of the run folders `runs` (all of one set, else
 * an error naming the folder and what differs) into `out`, with a run.json of the whole set there
 * (so that `--resume` can fill in what is missing). The summary goes to `summary`.
 */
void mergeRuns(const std::vector<std::filesystem::path>& runs, const std::filesystem::path& out, std::ostream& summary);
} // namespace tessera
