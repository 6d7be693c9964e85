#include "Evaluation/MatchSetReport.h"

#include "Evaluation/ReportText.h"

#include <fstream>
#include <ostream>

namespace tessera
{
namespace
{
std::string firstLine(const std::filesystem::path& file)
{
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  return line.empty() ? "failed" : line;
}

/** Copies a done match's folder into `target` by way of a temporary folder, so that no half copy looks done. */
void copyMatchFolder(const std::filesystem::path& from, const std::filesystem::path& target)
{
  std::filesystem::path partial = target;
  partial += ".partial";
  std::filesystem::remove_all(partial);
  std::filesystem::create_directories(partial.parent_path());
  std::filesystem::copy(from, partial, std::filesystem::copy_options::recursive);
  std::filesystem::remove_all(target);
  std::filesystem::rename(partial, target);
}

/** report.md's closing section on the matches that are not in it. */
std::string unplayedMarkdown(const Report& report)
{
  std::string md = "\n## Matches not in this report\n\n";
  for(const UnplayedMatch& m : report.failed)
    md += "- seed " + std::to_string(m.seed) + ": failed: " + m.error + "\n";
  for(const UnplayedMatch& m : report.missing)
    md += "- seed " + std::to_string(m.seed) + ": missing (no run folder has it)\n";
  return md;
}
} // namespace

bool matchDone(const std::filesystem::path& runFolder, const PlannedMatch& match)
{
  const std::filesystem::path folder = runFolder / match.folder;
  return std::filesystem::is_regular_file(folder / "match.json") && !std::filesystem::exists(folder / "error.txt");
}

std::vector<CollectedMatch> collectMatches(const MatchSet& set, const std::vector<std::filesystem::path>& runFolders)
{
  std::vector<CollectedMatch> collected;
  for(const PlannedMatch& match : plannedMatches(set))
  {
    CollectedMatch c;
    c.match = match;
    for(const std::filesystem::path& run : runFolders)
    {
      if(matchDone(run, match))
      {
        c.state = CollectedMatch::done;
        c.folder = run / match.folder;
        break;
      }
      if(c.state == CollectedMatch::missing && std::filesystem::exists(run / match.folder / "error.txt"))
      {
        c.state = CollectedMatch::failed;
        c.folder = run / match.folder;
        c.error = firstLine(c.folder / "error.txt");
      }
    }
    collected.push_back(c);
  }
  return collected;
}

std::vector<Report> writeSetReports(const MatchSet& set, const std::vector<CollectedMatch>& collected,
                                    const std::filesystem::path& out, const SetTiming& timing, std::ostream& summary)
{
  std::vector<Report> reports;
  for(const std::string& scenario : set.scenarios)
  {
    ReportHeader header;
    header.scene = set.sceneName;
    header.sceneFile = set.sceneFile;
    header.scenario = scenario;
    header.robot = set.robot;
    header.duration = set.duration;
    header.playersPerTeam = set.playersPerTeam;
    ReportTiming reportTiming;
    reportTiming.jobs = timing.jobs;
    reportTiming.threadsPerMatch = timing.threadsPerMatch;
    reportTiming.cores = timing.cores;
    reportTiming.totalWallTime = timing.totalWallTime;
    std::vector<std::filesystem::path> folders;
    std::vector<UnplayedMatch> failed, missing;
    for(const CollectedMatch& c : collected)
    {
      if(c.match.scenario != scenario)
        continue;
      if(c.state == CollectedMatch::done)
      {
        const std::filesystem::path target = out / c.match.folder;
        if(std::filesystem::weakly_canonical(c.folder) != std::filesystem::weakly_canonical(target))
          copyMatchFolder(c.folder, target);
        folders.push_back(target);
      }
      else
        (c.state == CollectedMatch::failed ? failed : missing).push_back({c.match.seed, c.error});
    }
    ScenarioReport report = readReport(header, folders, reportTiming, set.statistics);
    report.report.revision = set.revision;
    if(const auto p = set.parameters.find(scenario); p != set.parameters.end())
      report.report.parameters = p->second;
    report.report.failed = failed;
    report.report.missing = missing;
    const std::filesystem::path folder = set.compare ? out / scenario : out;
    writeReport(report, folder);
    if(!failed.empty() || !missing.empty())
    {
      std::ofstream md(folder / "report.md", std::ios::app);
      md << unplayedMarkdown(report.report);
    }
    summary << runSummary(report);
    if(!failed.empty() || !missing.empty())
      summary << failed.size() << " failed and " << missing.size() << " missing of " << set.matches
              << " matches (listed in report.json)\n";
    summary << "report: " << (folder / "report.md").string() << "\n\n";
    reports.push_back(report.report);
  }
  if(set.compare)
  {
    writeComparison(makeComparison(set.scenarios, reports), out);
    summary << "comparison: " << (out / "compare.md").string() << "\n";
  }
  return reports;
}
} // namespace tessera
