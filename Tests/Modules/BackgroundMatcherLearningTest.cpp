// Learning the background: convergence from noisy observations (against the variance of
// a running average, worked out by hand), the mirror gate tile by tile, and, through the
// module in a cycle, that a robot whose pose is mirrored does not overwrite the model with
// the wrong side.
#include "BackgroundMatcherScene.h"
#include "Framework/Cycle.h"
#include "Modules/Modeling/BackgroundMatcher/BackgroundMatcher.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace tessera;
using namespace tessera::test;

namespace
{
constexpr int columns = 64;

float l1(const ColourHistogram& a, const ColourHistogram& b)
{
  float sum = 0.f;
  for(std::size_t i = 0; i < ColourHistogram::numberOfBins; ++i)
    sum += std::abs(a[i] - b[i]);
  return sum;
}

/** One robot's BackgroundMatcher in a cycle; the test writes what the platform would. */
struct MatcherCycle
{
  explicit MatcherCycle(const BackgroundWall& wall, nlohmann::json parameters = nlohmann::json::object())
      : cycle(makeConfig(std::move(parameters)),
              ModulesConfig{{"TileHistograms", "BackgroundTiles", "BackgroundWall", "FrameInfo", "RobotPose",
                             "SideConfidence", "SharedBackground"},
                            {{"OrientationPDF", "BackgroundMatcher"}, {"BackgroundModel", "BackgroundMatcher"}}})
  {
    cycle.blackboard().provide<BackgroundWall>() = wall;
  }

  static Config makeConfig(nlohmann::json parameters)
  {
    Config config = Config::fromRoot(TESSERA_SOURCE_DIR "/Config");
    if(!parameters.contains("loadModel"))
      parameters["loadModel"] = false; // the source tree's model, if any, is not the test's
    config.setOverride("backgroundMatcher", std::move(parameters));
    return config;
  }

  /** One frame at `estimate` (the localization's belief) while the robot is at `truth`. */
  void frame(const std::vector<ColourHistogram>& background, const Pose2f& estimate, const Pose2f& truth,
             float sideConfidence = 0.95f)
  {
    Blackboard& b = cycle.blackboard();
    View view = see(b.get<BackgroundWall>(), background, estimate, truth);
    b.provide<BackgroundTiles>() = view.tiles;
    b.provide<TileHistograms>() = view.histograms;
    RobotPose& pose = b.provide<RobotPose>();
    pose.pose = estimate;
    pose.isValid = true;
    pose.validity = 0.9f;
    b.provide<SideConfidence>().confidence = sideConfidence;
    FrameInfo& frameInfo = b.provide<FrameInfo>();
    frameInfo.time += 1.0 / 30.0;
    ++frameInfo.frame;
    cycle.run();
  }

  const BackgroundModel& model() const { return cycle.blackboard().get<BackgroundModel>(); }
  const OrientationPDF& pdf() const { return cycle.blackboard().get<OrientationPDF>(); }

  Cycle cycle;
};

/** A robot at the centre turning on the spot: headings all around, in 7.5 deg steps. */
Pose2f lookingAround(int frame, const Eigen::Vector2f& position = Eigen::Vector2f::Zero())
{
  return Pose2f(normalizeAngle(degToRad(7.5f * static_cast<float>(frame))), position);
}
} // namespace

TEST(BackgroundLearning, ConvergesToTheTrueHistogramsFromNoisyObservations)
{
  // Each observation of a tile: P pixels drawn from its true histogram, so each bin b is
  // off by sigma_b = sqrt(p_b (1 - p_b) / P). The first 1 / rate observations are
  // averaged, a running average with rate r follows; in the long run its error has
  // variance r / (2 - r) sigma_b^2, and E|error| = sqrt(2 / pi) times the deviation.
  const BackgroundWall wall = circularWall(columns, 1);
  const std::vector<ColourHistogram> background = randomBackground(wall, 11);
  BackgroundModel model = emptyBackgroundModel(wall);
  BackgroundMatcherParameters parameters;
  parameters.learningRate = 0.05f;
  constexpr int pixels = 100, observations = 400;
  std::mt19937 random(5);

  View view;
  view.tiles.isValid = view.histograms.isValid = true;
  for(const WallTile& tile : wall.tiles)
    view.tiles.tiles.push_back({tile.index, tile.row, tile.column, {}, 0.f, 5.f});
  float singleError = 0.f;
  for(int k = 0; k < observations; ++k)
  {
    view.histograms.histograms.clear();
    for(const ColourHistogram& truth : background)
      view.histograms.histograms.push_back(sampled(truth, pixels, random));
    if(k == 0)
      for(std::size_t i = 0; i < background.size(); ++i)
        singleError += l1(view.histograms.histograms[i], background[i]) / static_cast<float>(background.size());
    learnBackground(model, view.tiles, view.histograms, 0.1 * k, parameters);
    if(k + 1 == parameters.learnedAfter - 1)
      EXPECT_FALSE(model.tiles[0].learned);
    if(k + 1 == parameters.learnedAfter)
      EXPECT_TRUE(model.tiles[0].learned);
  }

  const float r = parameters.learningRate;
  float expectedError = 0.f, error = 0.f;
  for(std::size_t i = 0; i < background.size(); ++i)
  {
    for(const float p : background[i].bins)
      expectedError += std::sqrt(2.f / pi) * std::sqrt(r / (2.f - r) * p * (1.f - p) / pixels);
    error += l1(model.tiles[i].histogram, background[i]);
    EXPECT_EQ(model.tiles[i].timesSeen, observations);
    EXPECT_NEAR(model.tiles[i].lastSeen, 0.1 * (observations - 1), 1e-9);
  }
  expectedError /= static_cast<float>(background.size());
  error /= static_cast<float>(background.size());
  EXPECT_NEAR(error, expectedError, 0.25f * expectedError) << "single observation: " << singleError;
  EXPECT_LT(error, 0.3f * singleError);
}

TEST(BackgroundLearning, LearnsFromScratchWhileThePoseIsKnownThenFindsTheOrientation)
{
  // Game start: the robot knows where it stands and turns on the spot; nothing is learned.
  const BackgroundWall wall = circularWall(columns);
  const std::vector<ColourHistogram> background = randomBackground(wall, 21);
  MatcherCycle robot(wall);
  for(int k = 0; k < 6 * 48; ++k) // six turns: every tile seen more often than learnedAfter
    robot.frame(background, lookingAround(k), lookingAround(k));
  EXPECT_EQ(robot.model().learnedCount(), wall.size());
  for(int i = 0; i < wall.size(); ++i)
    ASSERT_LT(l1(robot.model().tiles[i].histogram, background[i]), 1e-4f) << "tile " << i;

  // Later, the pose estimate is 40 deg off: the density points at the truth.
  const Pose2f truth(degToRad(-120.f), 1.f, 2.f);
  robot.frame(background, Pose2f(truth.rotation + degToRad(40.f), truth.translation), truth, 0.5f);
  EXPECT_LE(radToDeg(angleDistance(robot.pdf().peak, truth.rotation)), 4.f);
}

TEST(BackgroundLearning, MirroredPoseDoesNotOverwriteTheModelWithTheWrongSide)
{
  const BackgroundWall wall = circularWall(columns);
  const std::vector<ColourHistogram> background = randomBackground(wall, 31);
  // The model of this location was learned before (loaded from its file).
  const BackgroundModel learned = learnedModel(wall, background);
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("tessera-mirror-" + std::to_string(::getpid()) + ".json");
  saveBackgroundModel(learned, file);

  // The localization is sure of itself (validity 0.9, side confidence 0.95) but has the
  // robot on the wrong side: its estimate is the mirror image of the truth. The robot
  // turns and walks around while it believes that.
  auto wrongSide = [&](MatcherCycle& robot)
  {
    for(int k = 0; k < 200; ++k)
    {
      const Pose2f truth = lookingAround(k, Eigen::Vector2f(0.02f * static_cast<float>(k % 50), -0.8f));
      robot.frame(background, truth.mirrored(), truth);
    }
  };
  {
    MatcherCycle robot(wall, {{"modelFile", file.string()}, {"loadModel", true}});
    wrongSide(robot);
    EXPECT_GT(robot.pdf().mirroredProbability, 0.99f);
    ASSERT_EQ(robot.model().size(), learned.size());
    for(int i = 0; i < learned.size(); ++i)
    {
      ASSERT_EQ(robot.model().tiles[i].histogram.bins, learned.tiles[i].histogram.bins) << "tile " << i;
      ASSERT_EQ(robot.model().tiles[i].timesSeen, learned.tiles[i].timesSeen) << "tile " << i;
    }
  }
  {
    // The checks are what protect the model: without them (the matcher never informative
    // enough to contradict, no mirror gate) the same frames write each tile's opposite into it.
    MatcherCycle robot(
        wall, {{"modelFile", file.string()}, {"loadModel", true}, {"minInformativeness", 2.0}, {"mirrorGate", false}});
    wrongSide(robot);
    int overwritten = 0;
    for(int i = 0; i < learned.size(); ++i)
      overwritten += l1(robot.model().tiles[i].histogram, learned.tiles[i].histogram) > 0.1f ? 1 : 0;
    EXPECT_GT(overwritten, learned.size() / 2);
  }
  std::filesystem::remove(file);
}

TEST(BackgroundLearning, FollowsABackgroundThatChanges)
{
  // Spectators come and go: a quarter of the wall looks different now. With the pose
  // right, the running average moves the model to the new look.
  const BackgroundWall wall = circularWall(columns);
  const std::vector<ColourHistogram> before = randomBackground(wall, 41);
  std::vector<ColourHistogram> after = before;
  std::mt19937 random(43);
  for(int c = 0; c < columns / 4; ++c)
    for(int row = 0; row < wall.rows; ++row)
      after[static_cast<std::size_t>(row * columns + c)] = randomHistogram(random);

  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("tessera-change-" + std::to_string(::getpid()) + ".json");
  saveBackgroundModel(learnedModel(wall, before), file);
  MatcherCycle robot(wall, {{"modelFile", file.string()}, {"loadModel", true}});
  for(int k = 0; k < 48 * 40; ++k)
    robot.frame(after, lookingAround(k), lookingAround(k));
  float worst = 0.f;
  for(int i = 0; i < wall.size(); ++i)
    worst = std::max(worst, l1(robot.model().tiles[i].histogram, after[i]));
  EXPECT_LT(worst, 0.02f);
  std::filesystem::remove(file);
}

TEST(BackgroundLearning, DoesNotLearnWhileTheLocalizationIsUnsure)
{
  const BackgroundWall wall = circularWall(columns);
  const std::vector<ColourHistogram> background = randomBackground(wall, 51);
  MatcherCycle robot(wall);
  for(int k = 0; k < 100; ++k)
    robot.frame(background, lookingAround(k), lookingAround(k), /*sideConfidence*/ 0.6f);
  EXPECT_EQ(robot.model().learnedCount(), 0);
  for(const LearnedTile& tile : robot.model().tiles)
    ASSERT_EQ(tile.timesSeen, 0);
}

TEST(BackgroundLearning, MirrorGateKeepsATileFromWhatLooksLikeItsLearnedMirrorTile)
{
  // Eight columns: the mirror tile of column c is column c + 4.
  const BackgroundWall wall = circularWall(8, 1);
  const std::vector<ColourHistogram> background = randomBackground(wall, 5);
  BackgroundModel model = learnedModel(wall, background);
  model.tiles[7] = LearnedTile{}; // tile 3's mirror tile not learned yet
  const BackgroundModel before = model;
  auto mix = [&](std::size_t own, std::size_t mirror, float shareOfMirror)
  {
    ColourHistogram mixed;
    for(std::size_t b = 0; b < ColourHistogram::numberOfBins; ++b)
      mixed.bins[b] = shareOfMirror * background[mirror].bins[b] + (1.f - shareOfMirror) * background[own].bins[b];
    mixed.pixelCount = background[own].pixelCount;
    return mixed;
  };
  auto halfWay = [&](std::size_t own, std::size_t mirror)
  { return 0.5f * bhattacharyyaDistance(background[own], background[mirror]); };

  // Tile 0 sees 90 % of its mirror tile's histogram, tile 1 exactly its mirror tile's (the
  // view of a robot that believes the mirror image of its pose): both within half the
  // distance of the two tiles from the mirror tile. Tile 2 sees 30 % of its mirror tile's,
  // beyond that half; tile 3 its unlearned mirror tile's, with nothing to compare it with.
  const ColourHistogram nearMirror = mix(0, 4, 0.9f), nearOwn = mix(2, 6, 0.3f);
  ASSERT_LT(bhattacharyyaDistance(nearMirror, background[4]), halfWay(0, 4));
  ASSERT_GT(bhattacharyyaDistance(nearOwn, background[6]), halfWay(2, 6));
  View view;
  view.tiles.isValid = view.histograms.isValid = true;
  for(int index : {0, 1, 2, 3})
    view.tiles.tiles.push_back({index, 0, index, {}, 0.f, 5.f});
  view.histograms.histograms = {nearMirror, background[5], nearOwn, background[7]};
  BackgroundMatcherParameters parameters;
  parameters.learningRate = 0.5f; // one observation moves a learned tile half-way
  learnBackground(model, view.tiles, view.histograms, 1.0, parameters);

  for(std::size_t tile : {0, 1})
  {
    EXPECT_EQ(model.tiles[tile].histogram.bins, before.tiles[tile].histogram.bins) << "tile " << tile;
    EXPECT_EQ(model.tiles[tile].timesSeen, before.tiles[tile].timesSeen) << "tile " << tile;
  }
  for(std::size_t b = 0; b < ColourHistogram::numberOfBins; ++b)
  {
    // Half-way from the learned histogram to the observation (both sum to 1, so the sum stays 1).
    EXPECT_NEAR(model.tiles[2].histogram.bins[b], 0.5f * (background[2].bins[b] + nearOwn.bins[b]), 1e-6f);
    EXPECT_NEAR(model.tiles[3].histogram.bins[b], 0.5f * (background[3].bins[b] + background[7].bins[b]), 1e-6f);
  }
  EXPECT_EQ(model.tiles[2].timesSeen, before.tiles[2].timesSeen + 1);

  // Without the gate tile 1 takes in its mirror tile's view like any other.
  parameters.mirrorGate = false;
  learnBackground(model, view.tiles, view.histograms, 2.0, parameters);
  for(std::size_t b = 0; b < ColourHistogram::numberOfBins; ++b)
    EXPECT_NEAR(model.tiles[1].histogram.bins[b], 0.5f * (background[1].bins[b] + background[5].bins[b]), 1e-6f);
}
