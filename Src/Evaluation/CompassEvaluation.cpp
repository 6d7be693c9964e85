#include "Evaluation/CompassEvaluation.h"

#include "Evaluation/PerceptionRig.h"
#include "Framework/Config.h"
#include "Framework/ConfigError.h"
#include "Libs/Math/Angle.h"
#include "Representations/Configuration/BackgroundWall.h"
#include "Representations/Modeling/BackgroundModel.h"
#include "Representations/Modeling/OrientationPDF.h"
#include "Representations/Modeling/RobotPose.h"
#include "Representations/Modeling/SideConfidence.h"
#include "Representations/Perception/BackgroundTiles.h"

#include <cmath>
#include <iomanip>
#include <random>
#include <sstream>

namespace tessera
{
void CompassEvaluationSetup::validate() const
{
  const auto fail = [](const std::string& key, const std::string& message)
  { throw ConfigError("compass evaluation: key '" + key + "': " + message); };
  if(team != 1 && team != 2)
    fail("team", "expected 1 or 2");
  if(number < 1)
    fail("number", "must be at least 1");
  if(learningTurns < 1)
    fail("learningTurns", "must be at least 1");
  if(learningHeadYaws.empty())
    fail("learningHeadYaws", "name at least one head yaw");
  if(learningLooks < 1 || learningLooks > 100)
    fail("learningLooks", "expected 1 to 100");
  if(poses < 1)
    fail("poses", "must be at least 1");
  if(!(headYawRange >= 0.f && headYawRange <= 2.1f))
    fail("headYawRange", "expected 0 to 2.1 rad (the NAO's head yaw limit)");
  if(!(turnRange >= 0.f && turnRange < pi / 2.f))
    fail("turnRange", "expected 0 to pi/2 rad: a belief turned further is nearer the mirror image");
  if(minTiles < 1)
    fail("minTiles", "must be at least 1");
  if(!wall.is_null() && !wall.is_object())
    fail("wall", "expected the parameters of backgroundWallProvider.json as a JSON object");
}

std::vector<Eigen::Vector2f> learningGrid(float fieldLength, float fieldWidth)
{
  const float x = fieldLength / 4.f, y = fieldWidth / 5.f;
  return {Eigen::Vector2f(0.f, 0.f), Eigen::Vector2f(-x, y), Eigen::Vector2f(x, -y), Eigen::Vector2f(-x, -y),
          Eigen::Vector2f(x, y)};
}

namespace
{
ModulesConfig compassModules()
{
  return ModulesConfig{{"Image", "CameraInfo", "JointAngles", "FrameInfo", "TorsoMatrix", "InertialData",
                        "OdometryData", "GroundTruthRobotPose", "GroundTruthBall", "RobotPose", "SideConfidence"},
                       {{"FieldDimensions", "ConfigurationDataProvider"},
                        {"RobotDimensions", "ConfigurationDataProvider"},
                        {"CameraCalibration", "ConfigurationDataProvider"},
                        {"CameraIntrinsics", "ConfigurationDataProvider"},
                        {"BackgroundWall", "BackgroundWallProvider"},
                        {"CameraMatrix", "CameraMatrixProvider"},
                        {"BackgroundTiles", "TileProjector"},
                        {"TileHistograms", "HistogramProvider"},
                        {"OrientationPDF", "BackgroundMatcher"},
                        {"BackgroundModel", "BackgroundMatcher"},
                        {"SharedBackground", "NoTeammates"}}};
}

/** One upper-camera frame with the robot at `truth` (global frame) and its head at `yaw`, believing `estimate`. */
const OrientationPDF& frame(PerceptionRig& rig, const Pose2f& truth, float yaw, const Pose2f& estimate,
                            float sideConfidence)
{
  rig.cycle.blackboard().provide<RobotPose>() = RobotPose{estimate, Eigen::Matrix3f::Identity(), true, 0.9f, 0.0};
  rig.cycle.blackboard().provide<SideConfidence>().confidence = sideConfidence;
  rig.look(truth, yaw, 0.f);
  return rig.get<OrientationPDF>();
}

int tilesSeen(const PerceptionRig& rig)
{
  return static_cast<int>(rig.get<BackgroundTiles>().tiles.size());
}

/** A belief's frames as they come. */
struct BeliefTally
{
  int withinTen = 0, withinTwenty = 0, mirrorRejected = 0;
  std::vector<double> errors; // deg

  void add(const OrientationPDF& pdf, float trueRotation, bool mirrorRejects)
  {
    if(!pdf.isValid)
      return;
    const double error = radToDeg(angleDistance(pdf.peak, trueRotation));
    errors.push_back(error);
    withinTen += error <= 10.0 ? 1 : 0;
    withinTwenty += error <= 20.0 ? 1 : 0;
    mirrorRejected += mirrorRejects ? 1 : 0;
  }

  /** Shares of `frames` (a belief whose density is not valid counts as a miss). */
  BeliefResult result(int frames) const
  {
    const auto share = [&](int count) { return static_cast<double>(count) / std::max(frames, 1); };
    return BeliefResult{share(withinTen), share(withinTwenty), share(mirrorRejected), quantiles(errors)};
  }
};
} // namespace

Config compassConfig(const std::filesystem::path& configRoot, const ConfigSelection& selection,
                     const nlohmann::json& wall)
{
  if(!std::filesystem::is_directory(configRoot / "Locations" / selection.location))
    throw ConfigError((configRoot / "Locations" / selection.location).string() +
                      ": no such location (available: " + folderNames(configRoot / "Locations") + ")");
  Config config = Config::fromRoot(configRoot, selection);
  // The ring starts empty and stays in memory: what is judged is what this run learned.
  config.setOverride("backgroundMatcher", {{"loadModel", false}, {"saveModel", false}});
  // On a wall of several depths every learning view shows every depth (a robot on the field
  // sees one in turn, over many more frames), so that a depth is learned from as many views as
  // the ring and the ring's learning is that of a wall of one depth.
  config.setOverride("tileProjector", {{"probeAllDepths", true}});
  if(!wall.is_null())
    config.setOverride("backgroundWallProvider", wall);
  return config;
}

nlohmann::json wallParameters(const Config& config, const nlohmann::json& wall)
{
  if(!wall.is_null())
    return wall;
  if(const auto file = config.find("backgroundWallProvider.json"))
    return readJsonFile(*file);
  return nlohmann::json::object(); // BackgroundWallProvider's defaults
}

CompassEvaluation evaluateCompass(const CompassEvaluationSetup& setup)
{
  setup.validate();
  Scene scene = loadScene(setup.scene, {}, setup.configRoot);
  const std::string location = setup.location.empty() ? scene.location : setup.location;
  const float length = scene.field.fieldLength, width = scene.field.fieldWidth;
  const Config config = compassConfig(setup.configRoot, {"Default", location, "Default"}, setup.wall);
  PerceptionRig rig(std::move(scene), config, setup.team, setup.number, compassModules());

  CompassEvaluation e;
  e.scene = rig.scene.name;
  e.location = location;
  e.wall = wallParameters(config, setup.wall);
  e.poses = setup.poses;

  // Learning at known poses: the body turning in equal steps, the head looking ahead and to the sides.
  const std::vector<Eigen::Vector2f> places =
      setup.learningPlaces.empty() ? learningGrid(length, width) : setup.learningPlaces;
  const float step = 360.f / static_cast<float>(setup.learningTurns);
  for(const Eigen::Vector2f& place : places)
    for(int turn = 0; turn < setup.learningTurns; ++turn)
      for(const float yaw : setup.learningHeadYaws)
        for(int look = 0; look < setup.learningLooks; ++look)
        {
          const Pose2f pose(normalizeAngle(degToRad(step * static_cast<float>(turn))), place);
          frame(rig, pose, yaw, pose, 1.f);
        }
  const BackgroundModel& model = rig.get<BackgroundModel>();
  e.learnedTiles = model.learnedCount();
  e.ringTiles = model.size();
  e.depthScales = model.depthScales;
  e.columnsAtDepth.assign(model.depthScales.size(), 0);
  for(int column = 0; column < model.columns; ++column)
    ++e.columnsAtDepth[static_cast<std::size_t>(model.depthOf(column))];

  // Random poses on the field, nothing learned from here on (side confidence 0.5 is below
  // any learning gate). Three beliefs each: the truth, turned, mirrored.
  std::mt19937 random(setup.seed);
  std::uniform_real_distribution<float> x(-length / 2.f, length / 2.f), y(-width / 2.f, width / 2.f), angle(-pi, pi),
      yaw(-setup.headYawRange, setup.headYawRange), error(-setup.turnRange, setup.turnRange);
  BeliefTally truth, turned, mirrored;
  double tiles = 0.0;
  for(int k = 0; k < setup.poses; ++k)
  {
    // Drawn one by one: the order of a constructor's arguments is the compiler's.
    const float a = angle(random), px = x(random), py = y(random);
    const Pose2f pose(a, px, py);
    const float headYaw = yaw(random);
    const Pose2f turnedBelief(normalizeAngle(pose.rotation + error(random)), pose.translation);

    const OrientationPDF right = frame(rig, pose, headYaw, pose, 0.5f);
    if(!right.isValid || tilesSeen(rig) < setup.minTiles)
      continue;
    ++e.frames;
    tiles += tilesSeen(rig);
    truth.add(right, pose.rotation, right.mirroredProbability < 0.5f);
    const OrientationPDF wrong = frame(rig, pose, headYaw, turnedBelief, 0.5f);
    turned.add(wrong, pose.rotation, wrong.mirroredProbability < 0.5f);
    const OrientationPDF mirror = frame(rig, pose, headYaw, pose.mirrored(), 0.5f);
    mirrored.add(mirror, pose.rotation, mirror.mirroredProbability > 0.5f);
  }
  e.tiles = tiles / std::max(e.frames, 1);
  e.truth = truth.result(e.frames);
  e.turned = turned.result(e.frames);
  e.mirrored = mirrored.result(e.frames);
  return e;
}

std::string compassEvaluationText(const CompassEvaluation& e)
{
  std::ostringstream out;
  out << std::fixed << std::setprecision(1);
  out << e.scene << ", location " << e.location << ", wall " << e.wall.dump() << "\n"
      << "ring: " << e.learnedTiles << " of " << e.ringTiles << " tiles learned; " << e.frames << " of " << e.poses
      << " poses judged (" << e.tiles << " tiles seen on average)\n";
  if(e.depthScales.size() > 1)
  {
    out << "columns at depth:";
    for(std::size_t k = 0; k < e.depthScales.size() && k < e.columnsAtDepth.size(); ++k)
      out << (k > 0 ? "," : "") << " " << std::setprecision(2) << e.depthScales[k] << " x " << e.columnsAtDepth[k];
    out << std::setprecision(1) << "\n";
  }
  const auto line = [&](const char* name, const BeliefResult& b, const char* mirror)
  {
    out << "  " << name << ": peak within 10 deg " << 100.0 * b.withinTen << " %, within 20 deg "
        << 100.0 * b.withinTwenty << " %, " << mirror << " " << 100.0 * b.mirrorRejected << " %, peak error median "
        << b.peakError.median << " deg, p95 " << b.peakError.p95 << " deg\n";
  };
  line("belief = truth         ", e.truth, "mirror rejected");
  line("belief turned          ", e.turned, "mirror rejected");
  line("belief = mirror image  ", e.mirrored, "recognized as mirrored");
  return out.str();
}
} // namespace tessera
