// suitereport: the venue suite's table (Evaluation/SuiteReport.h) from the reports that
// Make/evaluate.sh had simmatch write, one folder a venue.
#include "Evaluation/SuiteReport.h"
#include "Framework/App.h"

#include <iostream>
#include <sstream>

using namespace tessera;

namespace
{
const char* usage = "usage: suitereport [--suite Scenes/Suite.json] [--scenarios Compass,NoCompass] --reports DIR\n"
                    "                   [--out DIR]\n"
                    "       suitereport [--suite Scenes/Suite.json] --list\n"
                    "Reads DIR/<venue>/<scenario>/report.json for every venue of the suite (simmatch --compare's\n"
                    "layout) and writes suite.md (the table: venue x scenario x metric) and suite.json into --out\n"
                    "(default: DIR). An error names the report that is missing or does not fit the others.\n"
                    "  --list  prints the suite's venues, one a line: the venue, a tab, its scene file\n";

int tabulate(CommandLine& line)
{
  const std::filesystem::path suiteFile = line.value("--suite", "Scenes/Suite.json");
  const std::string scenarioList = line.value("--scenarios", "Compass,NoCompass");
  const std::optional<std::string> reports = line.option("--reports");
  const std::optional<std::string> outOption = line.option("--out");
  const bool listOnly = line.flag("--list");
  line.positional(0, 0);
  if(listOnly)
  {
    for(const SuiteVenue& v : loadSuite(suiteFile).venues)
      std::cout << v.venue << "\t" << v.sceneFile.string() << "\n";
    return exitSuccess;
  }
  std::vector<std::string> scenarios;
  std::stringstream list(scenarioList);
  for(std::string s; std::getline(list, s, ',');)
    if(!s.empty())
      scenarios.push_back(s);
  if(scenarios.empty())
    throw std::invalid_argument("--scenarios: name at least one scenario");
  if(!reports)
    throw std::invalid_argument("--reports DIR: the folder Make/evaluate.sh wrote");
  const std::filesystem::path out = outOption.value_or(*reports);

  const SuiteTable table = suiteTable(loadSuite(suiteFile), scenarios, *reports);
  std::filesystem::create_directories(out);
  writeJsonFile(out / "suite.json", table);
  const std::string md = suiteMarkdown(table);
  writeTextFile(out / "suite.md", md);
  std::cout << md << "table: " << (out / "suite.md").string() << "\n";
  return exitSuccess;
}
} // namespace

int main(int argc, char** argv)
{
  return runApp(argc, argv, usage, tabulate);
}
