// tessera-graph: prints the module graph of a configuration in execution order and
// writes it as Graphviz DOT (REQUIRES solid, USES dashed).
#include "Framework/CommandLine.h"
#include "Framework/ModuleGraph.h"

#include <fstream>
#include <iostream>

using namespace tessera;

int main(int argc, char** argv)
{
  try
  {
    CommandLine line(argc, argv);
    if(line.flag("--help") || line.flag("-h"))
    {
      std::cout << "usage: tessera-graph [--config DIR] [--robot R] [--location L] [--scenario S] [--dot FILE]\n"
                   "Prints the modules of the selected configuration in execution order and, with --dot,\n"
                   "writes the graph of modules and representations as Graphviz DOT.\n";
      return 0;
    }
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
      std::ofstream(dotFile) << graph.toDot();
      std::cout << "\nDOT written to " << dotFile << " (render with: dot -Tpng " << dotFile << " -o graph.png)\n";
    }
    return 0;
  }
  catch(const std::exception& e)
  {
    std::cerr << "tessera-graph: " << e.what() << "\n";
    return 1;
  }
}
