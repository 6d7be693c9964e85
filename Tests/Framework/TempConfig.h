// A configuration directory in a fresh temporary folder, removed afterwards, for tests
// that write config files.
#pragma once

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace tessera
{
class TempConfig
{
public:
  TempConfig()
  {
    std::random_device seed;
    root = std::filesystem::temp_directory_path() / ("tessera-test-" + std::to_string(seed()));
    std::filesystem::create_directories(root);
  }
  ~TempConfig() { std::filesystem::remove_all(root); }
  TempConfig(const TempConfig&) = delete;
  TempConfig& operator=(const TempConfig&) = delete;

  std::filesystem::path write(const std::string& relativePath, const std::string& text) const
  {
    const std::filesystem::path file = root / relativePath;
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file) << text;
    return file;
  }

  std::filesystem::path root;
};
} // namespace tessera
