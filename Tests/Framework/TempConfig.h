// A configuration directory in a fresh temporary folder, removed afterwards, for tests
// that write config files; and the message of the ConfigError a piece of code throws.
#pragma once

#include "Framework/ConfigError.h"

#include <filesystem>
#include <fstream>
#include <functional>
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

/** The message of the ConfigError `f` throws; "" if it throws none. */
inline std::string errorOf(const std::function<void()>& f)
{
  try
  {
    f();
  }
  catch(const ConfigError& e)
  {
    return e.what();
  }
  return "";
}
} // namespace tessera
