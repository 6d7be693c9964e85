// A small world for the SelfLocator's tests and benchmark, without the simulator: a robot
// walks between random targets on the field (2012 unless told) with its head sweeping, the test
// plays the platform (true pose, odometry with noise, camera matrix, frame info, game state, and
// optionally a compass density), the OraclePerceptProvider turns the truth into percepts, and the
// SelfLocator runs on them through a Cycle.
#pragma once

#include "BackgroundMatcherScene.h"
#include "Framework/Cycle.h"
#include "Libs/Math/Angle.h"
#include "Modules/Modeling/BackgroundMatcher/BackgroundMatcher.h"
#include "Modules/Modeling/SelfLocator/SelfLocator.h"
#include "Representations/Infrastructure/GroundTruthBall.h"
#include "Representations/Infrastructure/GroundTruthRobotPose.h"
#include "Representations/Perception/CameraMatrix.h"

#include <functional>
#include <random>

namespace tessera::test
{
enum class Compass
{
  none,      // the OrientationPDF is flat and invalid
  synthetic, // peaked at the true orientation (10 deg; plus compassOffset), with a floor
  matcher    // the real matchBackground on a learned synthetic ring (BackgroundMatcherScene.h)
};

struct ScenarioSettings
{
  unsigned seed = 1;
  nlohmann::json selfLocator = nlohmann::json::object();
  nlohmann::json oracle = nlohmann::json::object();
  Compass compass = Compass::none;
  Pose2f start{0.f, -1.f, 0.f};
  bool walk = true;
  FieldDimensions field;                                  // the 2012 field
  std::function<float(std::int64_t frame)> compassOffset; // rad the synthetic density's peak is off the truth
  float compassFloor = 0.02f; // of the synthetic density outside its peak (the peak's maximum is 1)
  std::function<GamePhase(std::int64_t frame)> phase; // the game's phase each frame; none: PLAYING
};

class LocalizationScenario
{
public:
  explicit LocalizationScenario(const ScenarioSettings& settings)
      : settings(settings), field(settings.field), cycle(configFor(settings), modules()),
        random(settings.seed * 7919u + 17u), truth(settings.start)
  {
    Blackboard& b = cycle.blackboard();
    b.provide<FieldDimensions>() = field;
    b.provide<CameraInfo>() = CameraInfo{};
    b.provide<GameState>().phase = GamePhase::playing;
    b.provide<OrientationPDF>() = OrientationPDF{};
    if(settings.compass == Compass::matcher)
    {
      wall = circularWall(72);
      background = randomBackground(wall, settings.seed + 100u);
      model = learnedModel(wall, background);
    }
    pickTarget();
  }

  static ModulesConfig modules()
  {
    return ModulesConfig{{"OdometryData", "FrameInfo", "GroundTruthRobotPose", "GroundTruthBall", "CameraMatrix",
                          "CameraInfo", "GameState", "OrientationPDF", "FieldDimensions", "TeamSideEvidence"},
                         {{"GoalPercept", "OraclePerceptProvider"},
                          {"LinePercept", "OraclePerceptProvider"},
                          {"BallPercept", "OraclePerceptProvider"},
                          {"RobotPose", "SelfLocator"},
                          {"SideConfidence", "SelfLocator"}}};
  }

  static Config configFor(const ScenarioSettings& settings)
  {
    Config config = Config::fromRoot(TESSERA_SOURCE_DIR "/Config");
    nlohmann::json selfLocator = settings.selfLocator;
    if(!selfLocator.contains("seed"))
      selfLocator["seed"] = settings.seed;
    nlohmann::json oracle = settings.oracle;
    if(!oracle.contains("seed"))
      oracle["seed"] = settings.seed + 1000u;
    config.setOverride("selfLocator", selfLocator);
    config.setOverride("oraclePerceptProvider", oracle);
    return config;
  }

  /** One frame: the robot walks, the platform writes, the cycle runs. */
  void step()
  {
    constexpr float dt = 1.f / 30.f;
    if(settings.phase)
      cycle.blackboard().provide<GameState>().phase = settings.phase(frame);
    if(settings.walk)
    {
      // Towards the target: turn at up to 1 rad/s, walk at up to 0.25 m/s when facing it.
      const Eigen::Vector2f towards = target - truth.translation;
      if(towards.norm() < 0.3f)
        pickTarget();
      const float error = normalizeAngle(std::atan2(towards.y(), towards.x()) - truth.rotation);
      const float turn = std::clamp(2.f * error, -1.f, 1.f), forward = 0.25f * std::max(0.f, std::cos(error));
      const Pose2f moved(turn * dt, forward * dt, 0.f);
      truth = truth * moved;
      // The walk's odometry: the true step with a few per cent of noise.
      std::normal_distribution<float> n(0.f, 1.f);
      const Pose2f reported(moved.rotation * (1.f + 0.05f * n(random)) + 0.002f * n(random),
                            moved.translation.x() * (1.f + 0.05f * n(random)) + 0.001f * n(random), 0.001f * n(random));
      odometry = odometry * reported;
    }
    time += dt;
    Blackboard& b = cycle.blackboard();
    b.provide<FrameInfo>() = FrameInfo{time, frame++};
    b.provide<OdometryData>() = OdometryData{odometry, time};
    b.provide<GroundTruthRobotPose>() = GroundTruthRobotPose{truth, true, time};
    GroundTruthBall& ball = b.provide<GroundTruthBall>();
    ball.position = Eigen::Vector2f(0.5f, 0.3f);
    ball.relative = truth.inverse() * ball.position;
    const float yaw = 1.f * std::sin(2.f * pi * static_cast<float>(time) / 3.f);
    CameraMatrix& camera = b.provide<CameraMatrix>();
    camera.pose = Eigen::Translation3f(0.f, 0.f, 0.52f) * Eigen::AngleAxisf(yaw, Eigen::Vector3f::UnitZ()) *
                  Eigen::AngleAxisf(0.3f, Eigen::Vector3f::UnitY());
    camera.isValid = true;
    b.provide<OrientationPDF>() = compassDensity();
    cycle.run();
  }

  void run(int frames)
  {
    for(int i = 0; i < frames; ++i)
      step();
  }

  /** Moves the robot without telling the odometry. */
  void kidnap(const Pose2f& to)
  {
    truth = to;
    pickTarget();
  }

  const RobotPose& pose() const { return cycle.blackboard().get<RobotPose>(); }
  float sideConfidence() const { return cycle.blackboard().get<SideConfidence>().confidence; }
  float positionError() const { return (pose().pose.translation - truth.translation).norm(); }
  float rotationError() const { return angleDistance(pose().pose.rotation, truth.rotation); }
  /** The errors against the nearer of the truth and its mirror image. */
  float symmetricPositionError() const
  {
    return std::min(positionError(), (pose().pose.translation - truth.mirrored().translation).norm());
  }
  float symmetricRotationError() const { return std::min(rotationError(), pi - rotationError()); }
  /** Facing within 90 degrees of the true orientation: the playing direction is right. */
  bool correctSide() const { return rotationError() < pi / 2.f; }

  ScenarioSettings settings;
  FieldDimensions field;
  Cycle cycle;
  std::mt19937 random;
  Pose2f truth;
  Pose2f odometry;
  double time = 0.0;
  std::int64_t frame = 0;

private:
  void pickTarget()
  {
    const float marginX = field.halfLength() - 0.6f, marginY = field.halfWidth() - 0.5f;
    std::uniform_real_distribution<float> x(-marginX, marginX), y(-marginY, marginY);
    target = {x(random), y(random)};
  }

  OrientationPDF compassDensity()
  {
    OrientationPDF pdf;
    const RobotPose& estimate = cycle.blackboard().contains(representationName<RobotPose>())
                                    ? cycle.blackboard().get<RobotPose>()
                                    : RobotPose{};
    if(settings.compass == Compass::synthetic)
    {
      const float sigma = degToRad(10.f);
      const float peak = truth.rotation + (settings.compassOffset ? settings.compassOffset(frame) : 0.f);
      for(int k = 0; k < orientationBins; ++k)
      {
        const float d = angleDistance(binOrientation(k), peak);
        pdf.density[static_cast<std::size_t>(k)] = settings.compassFloor + std::exp(-0.5f * d * d / (sigma * sigma));
      }
      normalize(pdf.density);
      pdf.peak = peakOrientation(pdf.density);
      pdf.informativeness = informativeness(pdf.density);
      pdf.mirroredProbability = mirroredProbability(pdf.density, estimate.pose.rotation, pi / 2.f);
      pdf.tilesUsed = 12;
      pdf.isValid = true;
    }
    else if(settings.compass == Compass::matcher)
    {
      const View view = see(wall, background, estimate.pose, truth);
      pdf = matchBackground(model, wall, view.tiles, view.histograms, matcherParameters);
    }
    return pdf;
  }

  Eigen::Vector2f target = Eigen::Vector2f::Zero();
  BackgroundWall wall;
  std::vector<ColourHistogram> background;
  BackgroundModel model;
  BackgroundMatcherParameters matcherParameters;
};
} // namespace tessera::test
