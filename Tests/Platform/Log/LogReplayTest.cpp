#include "Platform/Log/LogReplay.h"
#include "Platform/Log/Logger.h"
#include "Representations/Infrastructure/FrameInfo.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <random>

using namespace tessera;
using ::testing::HasSubstr;

namespace tessera
{
struct ReplaySquare
{
  double value = 0;
};
TESSERA_REPRESENTATION(ReplaySquare, value)
struct ReplaySum
{
  double value = 0;
  int frames = 0;
};
TESSERA_REPRESENTATION(ReplaySum, value, frames)

struct ReplaySquarerParameters
{
  double scale = 1.0;

  void validate() const {} // any (finite) scale
};
TESSERA_SERIALIZE(ReplaySquarerParameters, scale)

/** ReplaySquare = scale * time^2. */
class ReplaySquarer : public Module
{
  Requires<FrameInfo> frameInfo{this};
  Provides<ReplaySquare> square{this};
  Parameters<ReplaySquarerParameters> parameters{this};

public:
  void update() override { square->value = parameters->scale * frameInfo->time * frameInfo->time; }
};
MAKE_MODULE(ReplaySquarer)

/** A running sum over frames: state, so that replay must run frames in order to agree. */
class ReplayAccumulator : public Module
{
  Requires<ReplaySquare> square{this};
  Provides<ReplaySum> sum{this};

public:
  void update() override
  {
    sum->value += square->value;
    ++sum->frames;
  }
};
MAKE_MODULE(ReplayAccumulator)
} // namespace tessera

namespace
{
class LogReplayTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    root = std::filesystem::temp_directory_path() / ("tessera-replay-" + std::to_string(std::random_device{}()));
    std::filesystem::create_directories(root / "Scenarios/Default");
    std::ofstream(root / "Scenarios/Default/modules.json") << R"({
      "platform": ["FrameInfo"],
      "providers": {"ReplaySquare": "ReplaySquarer", "ReplaySum": "ReplayAccumulator"}
    })";
  }
  void TearDown() override { std::filesystem::remove_all(root); }

  /** Runs the cycle on a platform that writes FrameInfo, recording everything; returns the sums. */
  std::vector<double> record(int frames)
  {
    const Config config = Config::fromRoot(root);
    Cycle cycle(config);
    Logger logger({"FrameInfo", "ReplaySquare", "ReplaySum"}, config, root / "match.log");
    std::vector<double> sums;
    for(int f = 0; f < frames; ++f)
    {
      cycle.blackboard().provide<FrameInfo>() = {0.1 * f + 0.01 * (f % 3), f};
      cycle.run();
      logger.record(cycle.blackboard(), f);
      sums.push_back(cycle.blackboard().get<ReplaySum>().value);
    }
    return sums;
  }

  std::filesystem::path root;
};
} // namespace

TEST_F(LogReplayTest, ReplayReproducesTheRecordedModuleOutputsExactly)
{
  const std::vector<double> recorded = record(20);
  LogReplay replay(root / "match.log", Config::fromRoot(root));
  EXPECT_EQ(replay.fed(), std::vector<std::string>{"FrameInfo"});
  std::size_t f = 0;
  while(replay.step())
  {
    const LogFrame& frame = replay.currentFrame();
    EXPECT_EQ(replay.cycle().blackboard().get<ReplaySum>().value, recorded[f]);
    EXPECT_EQ(nlohmann::json(replay.cycle().blackboard().get<ReplaySquare>()), frame.representations["ReplaySquare"]);
    ++f;
  }
  EXPECT_EQ(f, 20u);
}

TEST_F(LogReplayTest, ChangedParametersChangeOnlyTheRerunModule)
{
  record(5);
  Config config = Config::fromRoot(root);
  config.setOverride("replaySquarer", {{"scale", 2.0}});
  LogReplay replay(root / "match.log", config);
  while(replay.step())
    EXPECT_DOUBLE_EQ(replay.cycle().blackboard().get<ReplaySquare>().value,
                     2.0 * replay.currentFrame().representations["ReplaySquare"]["value"].get<double>());
}

TEST_F(LogReplayTest, FedModuleIsReplacedByTheLog)
{
  record(5);
  Config config = Config::fromRoot(root);
  config.setOverride("replaySquarer", {{"scale", 2.0}}); // would change ReplaySquare if it ran
  LogReplay replay(root / "match.log", config, {"ReplaySquarer"});
  // Only ReplayAccumulator runs: it reads ReplaySquare; nobody reads FrameInfo now.
  EXPECT_EQ(replay.fed(), std::vector<std::string>{"ReplaySquare"});
  EXPECT_EQ(replay.unread(), std::vector<std::string>{"FrameInfo"});
  while(replay.step())
    EXPECT_EQ(nlohmann::json(replay.cycle().blackboard().get<ReplaySum>()),
              replay.currentFrame().representations["ReplaySum"]);
}

TEST_F(LogReplayTest, SeekAndStep)
{
  record(10);
  LogReplay replay(root / "match.log", Config::fromRoot(root), {"ReplayAccumulator"});
  replay.seek(7);
  ASSERT_TRUE(replay.step());
  EXPECT_EQ(replay.currentFrame().frame, 7);
  EXPECT_EQ(replay.position(), 8u);
  EXPECT_TRUE(replay.step());
  EXPECT_TRUE(replay.step());
  EXPECT_FALSE(replay.step());
  EXPECT_THROW(replay.seek(11), LogError);
}

TEST_F(LogReplayTest, AGraphWhosePlatformTheLogLacksIsAnErrorThatSaysWhatToDo)
{
  const Config config = Config::fromRoot(root);
  {
    Logger logger({"ReplaySquare"}, config, root / "squares.log");
    Blackboard blackboard;
    blackboard.provide<ReplaySquare>();
    logger.record(blackboard, 0);
  }
  try
  {
    LogReplay replay(root / "squares.log", config);
    FAIL() << "expected a LogError";
  }
  catch(const LogError& e)
  {
    EXPECT_THAT(e.what(), HasSubstr("squares.log: does not hold FrameInfo, which the platform provides in " +
                                    (root / "Scenarios/Default/modules.json").string()));
    EXPECT_THAT(e.what(), HasSubstr("replay it in a scenario whose platform it holds (--scenario)"));
  }
}

TEST_F(LogReplayTest, FeedingWhatTheLogLacksIsAnError)
{
  const Config config = Config::fromRoot(root);
  {
    Cycle cycle(config);
    Logger logger({"FrameInfo"}, config, root / "thin.log");
    cycle.run();
    logger.record(cycle.blackboard(), 0);
  }
  try
  {
    LogReplay replay(root / "thin.log", config, {"ReplaySquarer"});
    FAIL() << "expected a LogError";
  }
  catch(const LogError& e)
  {
    EXPECT_THAT(e.what(), HasSubstr("thin.log: does not hold ReplaySquare, so it cannot replace ReplaySquarer"));
  }
  try
  {
    LogReplay replay(root / "thin.log", config, {"ReplayAcumulator"});
    FAIL() << "expected a LogError";
  }
  catch(const LogError& e)
  {
    EXPECT_THAT(e.what(), HasSubstr("did you mean ReplayAccumulator?"));
  }
}
