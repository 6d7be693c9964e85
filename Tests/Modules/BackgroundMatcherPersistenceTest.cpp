// Keeping the background model per location: a round trip through the file, atomic
// writes, and bad files (corrupt, another format version, another wall) reported with
// their path and left exactly as they were.
#include "BackgroundMatcherScene.h"
#include "Framework/Cycle.h"
#include "Modules/Modeling/BackgroundMatcher/BackgroundMatcher.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

using namespace tessera;
using namespace tessera::test;

namespace
{
constexpr int columns = 64;

/** A config root in a fresh temporary folder with one location, removed afterwards. */
struct TemporaryConfig
{
  TemporaryConfig()
  {
    std::random_device seed;
    root = std::filesystem::temp_directory_path() / ("tessera-matcher-" + std::to_string(seed()));
    std::filesystem::create_directories(root / "Locations" / "Lab");
  }
  ~TemporaryConfig() { std::filesystem::remove_all(root); }

  std::filesystem::path modelFile() const { return root / "Locations" / "Lab" / "backgroundModel.json"; }

  std::filesystem::path root;
};

std::string contents(const std::filesystem::path& file)
{
  std::ifstream stream(file, std::ios::binary);
  std::stringstream text;
  text << stream.rdbuf();
  return text.str();
}

void write(const std::filesystem::path& file, const std::string& text)
{
  std::ofstream(file, std::ios::binary) << text;
}

/** A robot with a BackgroundMatcher that saves, at location "Lab" below `root`. */
struct Robot
{
  Robot(const std::filesystem::path& root, const BackgroundWall& wall, nlohmann::json parameters)
      : cycle(makeConfig(root, std::move(parameters)),
              ModulesConfig{{"TileHistograms", "BackgroundTiles", "BackgroundWall", "FrameInfo", "RobotPose",
                             "SideConfidence", "SharedBackground"},
                            {{"OrientationPDF", "BackgroundMatcher"}, {"BackgroundModel", "BackgroundMatcher"}}})
  {
    cycle.blackboard().provide<BackgroundWall>() = wall;
  }

  static Config makeConfig(const std::filesystem::path& root, nlohmann::json parameters)
  {
    Config config = Config::fromRoot(root, ConfigSelection{"Default", "Lab", "Default"});
    parameters["saveModel"] = true;
    config.setOverride("backgroundMatcher", std::move(parameters));
    return config;
  }

  /** Turns on the spot at the centre for `frames` frames, sure of its pose or not. */
  void turn(const std::vector<ColourHistogram>& background, int frames, float sideConfidence = 0.95f)
  {
    Blackboard& b = cycle.blackboard();
    for(int k = 0; k < frames; ++k)
    {
      const Pose2f pose(normalizeAngle(degToRad(7.5f * static_cast<float>(k))), 0.f, 0.f);
      View view = see(b.get<BackgroundWall>(), background, pose, pose);
      b.provide<BackgroundTiles>() = view.tiles;
      b.provide<TileHistograms>() = view.histograms;
      b.provide<RobotPose>() = RobotPose{pose, Eigen::Matrix3f::Identity(), true, 0.9f, 0.0};
      b.provide<SideConfidence>().confidence = sideConfidence;
      b.provide<FrameInfo>().time += 1.0 / 30.0;
      cycle.run();
    }
  }

  const BackgroundModel& model() const { return cycle.blackboard().get<BackgroundModel>(); }

  Cycle cycle;
};

void expectSameModel(const BackgroundModel& a, const BackgroundModel& b)
{
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.rows, b.rows);
  EXPECT_EQ(a.columns, b.columns);
  for(int i = 0; i < a.size(); ++i)
  {
    ASSERT_EQ(a.tiles[i].histogram.bins, b.tiles[i].histogram.bins) << "tile " << i;
    ASSERT_EQ(a.tiles[i].histogram.pixelCount, b.tiles[i].histogram.pixelCount) << "tile " << i;
    ASSERT_EQ(a.tiles[i].timesSeen, b.tiles[i].timesSeen) << "tile " << i;
    ASSERT_EQ(a.tiles[i].lastSeen, b.tiles[i].lastSeen) << "tile " << i;
    ASSERT_EQ(a.tiles[i].learned, b.tiles[i].learned) << "tile " << i;
  }
}

int filesIn(const std::filesystem::path& folder)
{
  int count = 0;
  for([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(folder))
    ++count;
  return count;
}
} // namespace

TEST(BackgroundPersistence, ModelSurvivesARestartAtTheSameLocation)
{
  TemporaryConfig config;
  const BackgroundWall wall = circularWall(columns);
  const std::vector<ColourHistogram> background = randomBackground(wall, 61);
  BackgroundModel learned;
  {
    Robot robot(config.root, wall, {{"saveInterval", 1000.0}});
    robot.turn(background, 100);
    learned = robot.model();
    EXPECT_GT(learned.learnedCount(), 0);
    EXPECT_FALSE(std::filesystem::exists(config.modelFile())); // not yet: saved at the end
  }
  ASSERT_TRUE(std::filesystem::exists(config.modelFile()));
  EXPECT_EQ(filesIn(config.modelFile().parent_path()), 1); // no temporary file left
  const BackgroundModelFile file = BackgroundModelFile::load(config.modelFile());
  ASSERT_EQ(file.status, BackgroundModelFile::Status::loaded) << file.message;
  EXPECT_EQ(file.model.formatVersion, BackgroundModel::currentFormatVersion);
  expectSameModel(file.model, learned);

  // Restarted, unsure of its pose (nothing learned this time): the same knowledge base.
  Robot restarted(config.root, wall, {});
  restarted.turn(background, 1, 0.5f);
  expectSameModel(restarted.model(), learned);
}

TEST(BackgroundPersistence, SavesPeriodicallyWhileLearning)
{
  TemporaryConfig config;
  const BackgroundWall wall = circularWall(columns);
  const std::vector<ColourHistogram> background = randomBackground(wall, 62);
  Robot robot(config.root, wall, {{"saveInterval", 1.0}});
  robot.turn(background, 20); // 0.67 s
  EXPECT_FALSE(std::filesystem::exists(config.modelFile()));
  robot.turn(background, 20); // 1.33 s
  ASSERT_TRUE(std::filesystem::exists(config.modelFile()));
  const BackgroundModelFile file = BackgroundModelFile::load(config.modelFile());
  EXPECT_EQ(file.status, BackgroundModelFile::Status::loaded) << file.message;
  EXPECT_GT(file.model.learnedCount(), 0);
}

TEST(BackgroundPersistence, ModelFileParameterIsRelativeToTheConfigRoot)
{
  TemporaryConfig config;
  const BackgroundWall wall = circularWall(columns);
  {
    Robot robot(config.root, wall, {{"modelFile", "Elsewhere/model.json"}});
    robot.turn(randomBackground(wall, 63), 10);
    const auto& matcher = dynamic_cast<const BackgroundMatcher&>(*robot.cycle.graph().nodes().front().module);
    EXPECT_EQ(matcher.modelFile(), config.root / "Elsewhere" / "model.json");
  }
  EXPECT_TRUE(std::filesystem::exists(config.root / "Elsewhere" / "model.json"));
}

TEST(BackgroundPersistence, CorruptFileIsReportedWithItsPathAndLeftAlone)
{
  TemporaryConfig config;
  const BackgroundWall wall = circularWall(columns);
  const std::vector<ColourHistogram> background = randomBackground(wall, 64);
  const std::vector<std::string> badFiles = {
      "{ \"formatVersion\": 1, \"rows\": 2, \"columns\": 64, \"tiles\": [", // cut off mid-write
      "",
      "{ \"formatVersion\": 99, \"rows\": 2, \"columns\": 64, \"tiles\": [] }", // another format
      "{ \"formatVersion\": 1, \"rows\": 2, \"columns\": 64, \"tile0Centre\": [0, 0, 0], \"tiles\": [] }",
      nlohmann::json(learnedModel(circularWall(72), randomBackground(circularWall(72), 1))).dump(), // another wall
  };
  for(const std::string& bad : badFiles)
  {
    SCOPED_TRACE(bad.substr(0, 60));
    write(config.modelFile(), bad);
    ::testing::internal::CaptureStderr();
    {
      Robot robot(config.root, wall, {{"saveInterval", 0.5}});
      robot.turn(background, 60);                 // learns, and would save every 0.5 s
      EXPECT_GT(robot.model().learnedCount(), 0); // it learns on in memory, from scratch
    }
    const std::string reported = ::testing::internal::GetCapturedStderr();
    EXPECT_NE(reported.find(config.modelFile().string()), std::string::npos) << reported;
    EXPECT_NE(reported.find("not overwritten"), std::string::npos) << reported;
    EXPECT_EQ(contents(config.modelFile()), bad);
    EXPECT_EQ(filesIn(config.modelFile().parent_path()), 1);
  }
}

TEST(BackgroundPersistence, LoadNamesWhatIsWrong)
{
  TemporaryConfig config;
  const BackgroundWall wall = circularWall(8, 1);
  nlohmann::json good = learnedModel(wall, randomBackground(wall, 2));
  auto loadWith = [&](const nlohmann::json& j)
  {
    write(config.modelFile(), j.dump());
    return BackgroundModelFile::load(config.modelFile());
  };
  EXPECT_EQ(loadWith(good).status, BackgroundModelFile::Status::loaded);

  nlohmann::json j = good;
  j["tiles"][3].erase("learned");
  BackgroundModelFile file = loadWith(j);
  EXPECT_EQ(file.status, BackgroundModelFile::Status::corrupt);
  EXPECT_NE(file.message.find("tiles[3]: missing \"learned\""), std::string::npos) << file.message;

  j = good;
  j["tiles"][5]["histogram"]["bins"][2] = -0.5;
  file = loadWith(j);
  EXPECT_NE(file.message.find("tiles[5].histogram.bins[2]"), std::string::npos) << file.message;

  j = good;
  j["tiles"][0]["histogram"]["bins"].erase(0);
  file = loadWith(j);
  EXPECT_NE(file.message.find("tiles[0].histogram.bins: expected an array of 14"), std::string::npos) << file.message;

  j = good;
  j["formatVersion"] = BackgroundModel::currentFormatVersion + 1;
  file = loadWith(j);
  EXPECT_EQ(file.status, BackgroundModelFile::Status::incompatible);
  EXPECT_FALSE(file.mayOverwrite());

  j = good;
  j["columnDepth"][3] = 1; // the wall of this model has one depth only
  file = loadWith(j);
  EXPECT_NE(file.message.find("columnDepth[3]: expected an index into depthScales"), std::string::npos)
      << file.message;

  j = good;
  j["depthScales"] = {1.0, 2.0}; // two depths, but no depth tiles
  file = loadWith(j);
  EXPECT_NE(file.message.find("depthTiles: expected an array of"), std::string::npos) << file.message;

  // Format 1 knew no depths: such a model still loads, every column at the wall as set up.
  j = good;
  j["formatVersion"] = 1;
  j.erase("depthScales");
  j.erase("columnDepth");
  j.erase("depthTiles");
  file = loadWith(j);
  EXPECT_EQ(file.status, BackgroundModelFile::Status::loaded) << file.message;
  EXPECT_EQ(file.model.columnDepth, std::vector<int>(static_cast<std::size_t>(file.model.columns), 0));
  EXPECT_EQ(file.model.formatVersion, BackgroundModel::currentFormatVersion);

  j = good;
  j.erase("formatVersion");
  EXPECT_EQ(loadWith(j).status, BackgroundModelFile::Status::corrupt);

  std::filesystem::remove(config.modelFile());
  file = BackgroundModelFile::load(config.modelFile());
  EXPECT_EQ(file.status, BackgroundModelFile::Status::missing);
  EXPECT_TRUE(file.mayOverwrite());
}

TEST(BackgroundPersistence, SaveReplacesTheFileWholeAndNamesItOnFailure)
{
  TemporaryConfig config;
  const BackgroundWall wall = circularWall(8, 1);
  const BackgroundModel first = learnedModel(wall, randomBackground(wall, 3));
  const BackgroundModel second = learnedModel(wall, randomBackground(wall, 4));
  saveBackgroundModel(first, config.modelFile());
  saveBackgroundModel(second, config.modelFile());
  expectSameModel(BackgroundModelFile::load(config.modelFile()).model, second);
  EXPECT_EQ(filesIn(config.modelFile().parent_path()), 1);

  // The folder cannot be made (a file stands in its place): an error naming the file.
  write(config.root / "blocked", "");
  try
  {
    saveBackgroundModel(first, config.root / "blocked" / "backgroundModel.json");
    FAIL() << "expected an error";
  }
  catch(const std::exception& e)
  {
    EXPECT_NE(std::string(e.what()).find("blocked"), std::string::npos) << e.what();
  }
}

TEST(BackgroundPersistence, AModelWithNumbersThatAreNotFiniteIsNotSaved)
{
  // learningRate 1e9 once learned NaN and saved it as null over a good model.
  TemporaryConfig config;
  const BackgroundWall wall = circularWall(8, 1);
  const BackgroundModel good = learnedModel(wall, randomBackground(wall, 3));
  saveBackgroundModel(good, config.modelFile());
  const std::string before = contents(config.modelFile());
  BackgroundModel broken = good;
  broken.tiles[5].histogram.bins[2] = std::nanf("");
  try
  {
    saveBackgroundModel(broken, config.modelFile());
    FAIL() << "expected an error";
  }
  catch(const std::runtime_error& e)
  {
    EXPECT_EQ(std::string(e.what()), config.modelFile().string() +
                                         ": not saved, the model's tiles[5].histogram.bins[2] is not a finite number "
                                         "(the old file is kept)");
  }
  EXPECT_EQ(contents(config.modelFile()), before);
  EXPECT_EQ(filesIn(config.modelFile().parent_path()), 1);
  // Nor can such a rate be configured.
  EXPECT_THROW(Robot(config.root, wall, {{"learningRate", 1e9}}), ConfigError);
}

TEST(BackgroundPersistence, AReadOnlyModelIsLoadedNeverReplacedAndSaidSo)
{
  TemporaryConfig config;
  const BackgroundWall wall = circularWall(8, 1);
  saveBackgroundModel(learnedModel(wall, randomBackground(wall, 3)), config.modelFile());
  std::filesystem::permissions(config.modelFile(), std::filesystem::perms::owner_read |
                                                       std::filesystem::perms::group_read |
                                                       std::filesystem::perms::others_read);
  const std::string before = contents(config.modelFile());
  const BackgroundModelFile file = BackgroundModelFile::load(config.modelFile());
  EXPECT_EQ(file.status, BackgroundModelFile::Status::loaded);
  EXPECT_TRUE(file.readOnly);
  EXPECT_FALSE(file.mayOverwrite());
  EXPECT_NE(file.message.find("read-only"), std::string::npos) << file.message;
  // A robot learning on it (with saving on) keeps the file as it was, even run as root.
  testing::internal::CaptureStderr();
  {
    Robot robot(config.root, wall, {{"saveInterval", 0.0}});
    robot.turn(randomBackground(wall, 4), 60);
  }
  const std::string said = testing::internal::GetCapturedStderr();
  EXPECT_NE(said.find(config.modelFile().string() + ": read-only"), std::string::npos) << said;
  EXPECT_EQ(contents(config.modelFile()), before);
  EXPECT_THROW(saveBackgroundModel(file.model, config.modelFile()), std::runtime_error);
  EXPECT_EQ(contents(config.modelFile()), before);
}

TEST(BackgroundPersistence, ASymbolicLinkStaysALinkAndItsFileIsReplaced)
{
  TemporaryConfig config;
  const BackgroundWall wall = circularWall(8, 1);
  const std::filesystem::path kept = config.root / "models" / "lab.json";
  std::filesystem::create_directories(kept.parent_path());
  saveBackgroundModel(learnedModel(wall, randomBackground(wall, 3)), kept);
  std::filesystem::create_symlink("../../models/lab.json", config.modelFile());
  const BackgroundModel second = learnedModel(wall, randomBackground(wall, 4));
  saveBackgroundModel(second, config.modelFile());
  EXPECT_TRUE(std::filesystem::is_symlink(config.modelFile()));
  EXPECT_EQ(std::filesystem::read_symlink(config.modelFile()), "../../models/lab.json");
  expectSameModel(BackgroundModelFile::load(kept).model, second);
  EXPECT_EQ(filesIn(kept.parent_path()), 1);
  EXPECT_EQ(filesIn(config.modelFile().parent_path()), 1);
}
