// compasseval: the background compass on rendered frames of a scene (Evaluation/CompassEvaluation.h):
// learns the ring at a grid of known poses, then judges its density at random poses with random
// head yaw, with the belief right, turned and mirrored. With --log, on a log's images instead,
// cross-validated (Evaluation/LogCompassEvaluation.h).
#include "Evaluation/CompassEvaluation.h"
#include "Evaluation/LogCompassEvaluation.h"
#include "Evaluation/MatchReport.h"
#include "Framework/App.h"
#include "Framework/Config.h"

#include <iostream>

using namespace tessera;

namespace
{
const std::string usage =
    std::string(
        "usage: compasseval [--scene SCENE.json] [--location L] [--wall JSON|FILE] [--player T:N] [--poses N]\n"
        "                   [--seed N] [--turn RAD] [--head-yaw RAD] [--min-tiles N] [--looks N] [--config DIR]\n"
        "                   [--out FILE]\n"
        "Learns the compass's ring at known poses (the field centre and four places round it, 18 body\n"
        "orientations, head yaw -0.5, 0, 0.5 rad), then at N random poses with random head yaw prints the\n"
        "share of frames whose density peaks within 10 and 20 deg of the truth, how often it rejects the\n"
        "mirror image and the peak error's median and p95, with the belief right, turned and mirrored.\n"
        "  --scene      default Scenes/Lab2012.json\n"
        "  --location   Config/Locations/<L> (default: the one the scene names)\n"
        "  --wall       the virtual wall instead of the location's backgroundWallProvider.json: a JSON object,\n"
        "               e.g. '{\"shape\": \"circle\", \"radius\": 9}', or a file holding one (merged over the "
        "defaults)\n"
        "  --player     the robot that looks, TEAM:NUMBER (default 1:1)\n"
        "  --poses      random poses (default 200); --seed their seed (default 2012)\n"
        "  --turn       rad, the turned belief is off by up to this either way (default 0.785)\n"
        "  --head-yaw   rad, head yaw uniform within this either way (default 1.5)\n"
        "  --min-tiles  frames seeing fewer tiles are not judged (default 4)\n"
        "  --looks      frames in a row at each learning view (default 1; a wall of several depthScales shows\n"
        "               every depth in each)\n"
        "  --out        also writes every number as JSON to FILE\n"
        "\n"
        "usage: compasseval --log LOG [--folds K] [--robot R] [--location L] [--wall JSON|FILE] [--min-tiles N]\n"
        "                   [--calibrate [--opening-angles]] [--truth CSV ...] [--config DIR] [--out FILE]\n"
        "The compass on the images of a log (e.g. logimport's): K folds of consecutive images; each fold's\n"
        "images are judged by a ring learned from the others' at their true poses (GroundTruthRobotPose, else\n"
        "the logged RobotPose). Prints each image's peak error, whether the mirror image is rejected and how\n"
        "many tiles it saw and how far (median, px) its field lines lie from the markings, then the shares\n"
        "within 10 and 20 deg and of mirror rejection with their spread over the folds.\n"
        "  --folds      K >= 2 (default 5; capped at the number of images), 0: leave one out\n"
        "  --robot, --location  Config/Robots/<R>, Config/Locations/<L> (default: what the log's header says)\n"
        "  --calibrate  first calibrate each camera's tilt and roll on the images' field lines (as cameracalibrate),\n"
        "               report each image's residual before and after, and judge the compass with that camera;\n"
        "               --opening-angles: its opening angles too\n") +
    poseTableUsage;

nlohmann::json wallOption(const std::string& text)
{
  if(!text.empty() && text.front() == '{')
    return parseJson(text, "--wall");
  if(!std::filesystem::is_regular_file(text))
    throw std::invalid_argument("--wall: neither a JSON object nor a file: " + text);
  return readJsonFile(text);
}

/** Prints `text` and, if `out` names a file, writes `numbers` there. */
int report(const std::string& text, const nlohmann::json& numbers, const std::string& out)
{
  std::cout << text;
  if(!out.empty())
    writeJsonFile(out, numbers);
  return exitSuccess;
}

int evaluateLog(CommandLine& line, const std::string& log)
{
  LogCompassSetup setup;
  setup.log = log;
  setup.folds = line.count("--folds", setup.folds, 0);
  setup.robot = line.value("--robot", "");
  setup.location = line.value("--location", "");
  if(const auto wall = line.option("--wall"))
    setup.wall = wallOption(*wall);
  setup.minTiles = line.count("--min-tiles", setup.minTiles, 1);
  setup.configRoot = line.value("--config", setup.configRoot.string());
  setup.calibrate = line.flag("--calibrate");
  setup.calibration.openingAngles = line.flag("--opening-angles");
  if(setup.calibration.openingAngles && !setup.calibrate)
    throw CommandLineError("--opening-angles is a part of --calibrate: give both");
  setup.truth = takePoseTableOptions(line);
  const std::string out = line.value("--out", "");
  line.positional(0, 0);
  const LogCompassEvaluation e = evaluateCompassOnLog(setup);
  return report(logCompassEvaluationText(e), e, out);
}

int evaluate(CommandLine& line)
{
  if(const auto log = line.option("--log"))
    return evaluateLog(line, *log);
  CompassEvaluationSetup setup;
  setup.scene = line.value("--scene", setup.scene.string());
  setup.location = line.value("--location", "");
  if(const auto wall = line.option("--wall"))
    setup.wall = wallOption(*wall);
  if(const auto player = line.option("--player"))
  {
    const std::size_t colon = player->find(':');
    try
    {
      if(colon == std::string::npos)
        throw std::invalid_argument("no colon");
      setup.team = std::stoi(player->substr(0, colon));
      setup.number = std::stoi(player->substr(colon + 1));
    }
    catch(const std::exception&)
    {
      throw std::invalid_argument("--player: expected TEAM:NUMBER, e.g. 1:2, got " + *player);
    }
  }
  setup.poses = line.count("--poses", setup.poses, 1);
  setup.seed = static_cast<std::uint32_t>(line.count("--seed", static_cast<int>(setup.seed), 0));
  setup.turnRange = static_cast<float>(line.number("--turn", setup.turnRange));
  setup.headYawRange = static_cast<float>(line.number("--head-yaw", setup.headYawRange));
  setup.minTiles = line.count("--min-tiles", setup.minTiles, 1);
  setup.learningLooks = line.count("--looks", setup.learningLooks, 1);
  setup.configRoot = line.value("--config", setup.configRoot.string());
  const std::string out = line.value("--out", "");
  line.positional(0, 0);

  const CompassEvaluation e = evaluateCompass(setup);
  return report(compassEvaluationText(e), e, out);
}
} // namespace

int main(int argc, char** argv)
{
  return runApp(argc, argv, usage, evaluate);
}
