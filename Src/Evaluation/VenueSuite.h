// The venue suite (Scenes/Suite.json): the scenes Make/evaluate.sh plays, each with the name of
// its row in the suite's table. Read strictly: a bad file is an error naming the file and key.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace tessera
{
struct SuiteVenue
{
  std::string venue;               // the row's name, e.g. "lab"
  std::filesystem::path scene;     // as written in the file, relative to it
  std::filesystem::path sceneFile; // the scene file (the suite file's folder / scene); it exists
};

struct VenueSuite
{
  std::string name;
  std::vector<SuiteVenue> venues; // in the file's order; at least one, names unique
};

/** `file`: {"name": ..., "scenes": [{"venue": ..., "scene": ...}, ...]}, JSON with comments. */
VenueSuite loadSuite(const std::filesystem::path& file);
} // namespace tessera
