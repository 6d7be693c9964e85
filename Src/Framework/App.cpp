#include "Framework/App.h"

#include <exception>
#include <filesystem>
#include <iostream>

namespace tessera
{
int runApp(int argc, char** argv, const std::string& usage, const std::function<int(CommandLine&)>& body)
{
  const std::string name = argc > 0 ? std::filesystem::path(argv[0]).filename().string() : "tessera";
  try
  {
    CommandLine line(argc, argv);
    if(line.flag("--help") || line.flag("-h"))
    {
      std::cout << usage;
      return exitSuccess;
    }
    if(line.flag("--version"))
    {
      std::cout << name << " " << codeRevision() << "\n";
      return exitSuccess;
    }
    return body(line);
  }
  catch(const std::exception& e)
  {
    std::cout.flush();
    std::cerr << name << ": " << e.what() << "\n";
    return exitError;
  }
}
} // namespace tessera
