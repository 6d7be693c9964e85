// What the app tests share: a folder of its own for each test, and an app run as a shell
// command in the source folder (the apps find ./Config and ./Scenes there) with its exit
// status and both outputs read back.
#pragma once

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

namespace tessera::apptest
{
inline std::string readText(const std::filesystem::path& file)
{
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

struct Result
{
  int status = -1;
  std::string out, err;
};

class FolderTest : public testing::Test
{
protected:
  void SetUp() override
  {
    folder = std::filesystem::temp_directory_path() / ("tessera-apps-" + std::to_string(std::random_device{}()));
    std::filesystem::create_directories(folder);
  }
  void TearDown() override { std::filesystem::remove_all(folder); }

  /** `command` (an app with its arguments, maybe a prefix) in the source folder, `input` its stdin. */
  Result runCommand(const std::string& command, const std::string& input = "") const
  {
    const std::filesystem::path out = folder / "stdout.txt", err = folder / "stderr.txt", in = folder / "stdin.txt";
    std::ofstream(in) << input;
    const std::string line =
        "cd " TESSERA_SOURCE_DIR " && " + command + " >" + out.string() + " 2>" + err.string() + " <" + in.string();
    const int status = std::system(line.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, readText(out), readText(err)};
  }

  std::filesystem::path folder;
};
} // namespace tessera::apptest
