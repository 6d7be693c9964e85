// The layers of DESIGN.md, checked on every #include in Src: a file may include its own
// layer and the layers below it, never one above.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include <unistd.h>

namespace
{
namespace fs = std::filesystem;

/** The folders under Src, each with the folders its files may include. */
const std::map<std::string, std::set<std::string>>& allowedIncludes()
{
  static const std::set<std::string> robotCode{"Framework", "Libs", "Representations", "Tools"};
  static const std::map<std::string, std::set<std::string>> rules = []
  {
    std::map<std::string, std::set<std::string>> r;
    r["Framework"] = {"Framework"};
    r["Libs"] = {"Framework", "Libs"};
    r["Representations"] = {"Framework", "Libs", "Representations"};
    r["Tools"] = robotCode;
    r["Modules"] = robotCode;
    r["Modules"].insert("Modules");
    r["Simulator"] = robotCode;
    r["Simulator"].insert("Simulator");
    r["Platform/Log"] = robotCode;
    r["Platform/Log"].insert("Platform/Log");
    r["Platform/Nao"] = r["Platform/Log"];
    r["Platform/Nao"].insert("Platform/Nao");
    r["Platform/Import"] = r["Platform/Nao"];
    r["Platform/Import"].insert("Platform/Import");
    r["Platform/Sim"] = r["Simulator"];
    r["Platform/Sim"].insert("Platform/Sim");
    r["Evaluation"] = {"Framework",    "Libs",         "Representations", "Tools",           "Modules",   "Simulator",
                       "Platform/Log", "Platform/Nao", "Platform/Sim",    "Platform/Import", "Evaluation"};
    r["Apps"] = r["Evaluation"];
    r["Apps"].insert("Apps");
    return r;
  }();
  return rules;
}

/** The layer a path under Src belongs to ("Platform/Sim" for Src/Platform/Sim/X.h), or "". */
std::string layerOf(const std::string& pathUnderSrc)
{
  for(const auto& [layer, allowed] : allowedIncludes())
    if(pathUnderSrc.rfind(layer + "/", 0) == 0)
      return layer;
  return "";
}

/** Every include in the files under `src` that reaches a layer its file may not use,
 *  as "file: include" lines; also files that lie in no known layer. */
std::vector<std::string> layerViolations(const fs::path& src)
{
  std::vector<std::string> violations;
  const std::regex include(R"re(^\s*#\s*include\s*"([^"]+)")re");
  for(const auto& entry : fs::recursive_directory_iterator(src))
  {
    const auto extension = entry.path().extension();
    if(!entry.is_regular_file() || (extension != ".h" && extension != ".cpp"))
      continue;
    const std::string file = fs::relative(entry.path(), src).generic_string();
    const std::string layer = layerOf(file);
    if(layer.empty())
    {
      violations.push_back(file + ": in no layer");
      continue;
    }
    std::ifstream stream(entry.path());
    std::string line;
    std::smatch match;
    while(std::getline(stream, line))
    {
      if(!std::regex_search(line, match, include))
        continue;
      const std::string included = match[1];
      const std::string target = layerOf(included);
      if(target.empty() && included.find('/') == std::string::npos)
        continue; // a file beside it
      if(target.empty() || !allowedIncludes().at(layer).contains(target))
        violations.push_back(file + ": " + included);
    }
  }
  return violations;
}

void write(const fs::path& path, const std::string& text)
{
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

class LayerFixture : public ::testing::Test
{
protected:
  fs::path root = fs::temp_directory_path() / ("tessera-layers-" + std::to_string(::getpid()));
  void TearDown() override { fs::remove_all(root); }
};

} // namespace

TEST(Layers, NoFileInSrcIncludesALayerAboveItsOwn)
{
  const auto violations = layerViolations(fs::path(TESSERA_SOURCE_DIR) / "Src");
  std::string listed;
  for(const auto& v : violations)
    listed += "  " + v + "\n";
  EXPECT_TRUE(violations.empty()) << "includes that go up a layer:\n" << listed;
}

TEST_F(LayerFixture, AnUpwardIncludeIsReported)
{
  write(root / "Libs/Math/Angle.h", "#include <cmath>\n");
  write(root / "Representations/Modeling/RobotPose.h", "#include \"Libs/Math/Angle.h\"\n");
  write(root / "Libs/Math/Pose2f.h", "#include \"Representations/Modeling/RobotPose.h\"\n");
  const auto violations = layerViolations(root);
  ASSERT_EQ(violations.size(), 1u);
  EXPECT_EQ(violations[0], "Libs/Math/Pose2f.h: Representations/Modeling/RobotPose.h");
}

TEST_F(LayerFixture, PlatformsDoNotSeeEachOtherOrTheSimulatorFromTheRobot)
{
  write(root / "Platform/Nao/NaoRobot.h", "#include \"Platform/Log/LogFile.h\"\n");
  write(root / "Platform/Log/LogFile.h", "#include \"Simulator/World.h\"\n");
  write(root / "Platform/Sim/SimulatedRobot.h", "#include \"Modules/Perception/X/X.h\"\n");
  const auto violations = layerViolations(root);
  EXPECT_EQ(violations.size(), 2u);
}

TEST_F(LayerFixture, AFileOutsideEveryLayerIsReported)
{
  write(root / "Misc/Helper.h", "\n");
  EXPECT_EQ(layerViolations(root), std::vector<std::string>{"Misc/Helper.h: in no layer"});
}
