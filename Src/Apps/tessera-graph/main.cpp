// tessera-graph: prints the module graph of a configuration in execution order and
// writes it as Graphviz DOT (REQUIRES solid, USES dashed).
#include "Framework/ModuleGraph.h"

#include <fstream>
#include <iostream>

using namespace tessera;

int main(int argc, char** argv)
{
  std::vector<std::string> args(argv + 1, argv + argc);
  try
  {
    Config config = Config::fromCommandLine(args);
    std::string dotFile;
    for(std::size_t i = 0; i < args.size(); ++i)
    {
      if(args[i] == "--dot" && i + 1 < args.size())
        dotFile = args[++i];
      else if(args[i] == "--help" || args[i] == "-h")
      {
        std::cout << "usage: tessera-graph [--config DIR] [--robot R] [--location L] [--scenario S] [--dot FILE]\n"
                     "Prints the modules of the selected configuration in execution order and, with --dot,\n"
                     "writes the graph of modules and representations as Graphviz DOT.\n";
        return 0;
      }
      else
      {
        std::cerr << "tessera-graph: unknown argument '" << args[i] << "' (see --help)\n";
        return 2;
      }
    }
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
