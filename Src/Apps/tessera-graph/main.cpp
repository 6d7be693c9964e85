// tessera-graph: prints the module graph of a configuration in execution order and
// writes it as Graphviz DOT (REQUIRES solid, USES dashed).
#include "Framework/App.h"
#include "Framework/ModuleGraph.h"

#include <fstream>
#include <iostream>

using namespace tessera;

namespace
{
const char* usage = "usage: tessera-graph [--config DIR] [--robot R] [--location L] [--scenario S] [--dot FILE]\n"
                    "Prints the modules of the selected configuration in execution order and, with --dot,\n"
                    "writes the graph of modules and representations as Graphviz DOT.\n";

int printGraph(CommandLine& line)
{
  const Config config = Config::fromCommandLine(line.arguments());
  const std::string dotFile = line.value("--dot", "");
  line.positional(0, 0);
  const ModulesConfig modules = ModulesConfig::load(config);
  const ModuleGraph graph = ModuleGraph::build(modules);
  const ConfigSelection& s = config.selection();
  std::cout << "Module graph of robot " << s.robot << ", location " << s.location << ", scenario " << s.scenario
            << "\n(" << modules.source << ")\n\n"
            << graph.describe();
  if(!dotFile.empty())
  {
    std::ofstream dot(dotFile);
    if(!(dot << graph.toDot()))
      throw std::runtime_error(dotFile + ": cannot be written");
    std::cout << "\nDOT written to " << dotFile << " (render with: dot -Tpng " << dotFile << " -o graph.png)\n";
  }
  return exitSuccess;
}
} // namespace

int main(int argc, char** argv)
{
  return runApp(argc, argv, usage, printGraph);
}
