// cameracalibrate: the camera's tilt and roll corrections (and opening angles) from the field
// lines in a log's images taken at known poses (Evaluation/LogCalibration.h), written as the
// robot's cameraCalibration.json (and cameraIntrinsics.json), atomically. An app of its own
// rather than a logimport option: it reads any log with images and poses (logimport's, a
// robot's tessera --record, a simulator's), and it runs the perception, which the importer
// does not link.
#include "Evaluation/LogCalibration.h"
#include "Evaluation/MatchReport.h"
#include "Framework/App.h"
#include "Framework/AtomicFile.h"
#include "Libs/Math/Angle.h"

#include <iostream>
#include <sstream>

using namespace tessera;

namespace
{
const std::string usage =
    std::string("usage: cameracalibrate LOG [--camera upper|lower] [--opening-angles] [--robot R] [--location L]\n"
                "                       [--config DIR] [--out DIR] [--dry-run] [--json FILE] [--truth CSV ...]\n"
                "Finds the field lines in the log's images of the camera (the perception as the configuration has\n"
                "it), and fits the camera's tilt and roll corrections (with --opening-angles also both opening\n"
                "angles, from at least 3 images) that put them onto the field's markings, seen from the images'\n"
                "known poses. Prints each value with its standard error and the residuals (px) before and after;\n"
                "then writes the robot's cameraCalibration.json (the other camera's and the body's corrections\n"
                "kept) and, with --opening-angles, its cameraIntrinsics.json, each atomically. Too few points,\n"
                "no field lines, or points that do not fit the markings afterwards are errors: nothing is written.\n"
                "  --camera          the camera to calibrate (default upper)\n"
                "  --robot, --location  Config/Robots/<R>, Config/Locations/<L> (default: what the log's header says)\n"
                "  --out DIR         where the files go (default: Config/Robots/<R>/; the robot Default is every\n"
                "                    uncalibrated robot's, so for it --out is required)\n"
                "  --dry-run         print the calibration, write nothing\n"
                "  --json FILE       also writes every number of the fit as JSON\n") +
    poseTableUsage;

/** A JSON file as the configuration holds it: a comment saying where it came from, then the values. */
std::string configText(const std::string& comment, const nlohmann::json& values)
{
  return "// " + comment + "\n" + values.dump(2) + "\n";
}

int calibrate(CommandLine& line)
{
  LogCalibrationSetup setup;
  setup.camera = line.choice("--camera", {"upper", "lower"}, "upper") == "upper" ? CameraId::upper : CameraId::lower;
  setup.settings.openingAngles = line.flag("--opening-angles");
  setup.robot = line.value("--robot", "");
  setup.location = line.value("--location", "");
  setup.configRoot = line.value("--config", setup.configRoot.string());
  setup.truth = takePoseTableOptions(line);
  const std::string out = line.value("--out", "");
  const bool dryRun = line.flag("--dry-run");
  const std::string json = line.value("--json", "");
  setup.log = line.positional(1, 1).front();

  const LogCalibration c = calibrateFromLog(setup);
  std::cout << logCalibrationText(c);
  if(!json.empty())
    writeJsonFile(json, c);
  if(dryRun)
    return exitSuccess;
  if(out.empty() && c.robot == "Default")
    throw CommandLineError("the robot is Default, whose files every uncalibrated robot reads; name the robot "
                           "(--robot R, its folder Config/Robots/R) or the folder to write to (--out DIR)");
  const std::filesystem::path folder = out.empty() ? setup.configRoot / "Robots" / c.robot : std::filesystem::path(out);
  const bool upper = c.result.camera == CameraId::upper;
  std::ostringstream origin;
  origin.precision(3);
  origin << "Found by cameracalibrate from " << c.log << ": camera " << enumName(c.result.camera) << ", "
         << c.result.imagesUsed << " images, " << c.result.points << " field-line points, median residual "
         << c.result.medianBefore << " px before, " << c.result.medianAfter << " px after. Radians.";

  CameraCalibration calibration = c.configured;
  (upper ? calibration.upperCamera : calibration.lowerCamera) = c.result.calibrated.calibration.camera(upper);
  writeFileAtomically(folder / "cameraCalibration.json", configText(origin.str(), calibration));
  std::cout << "cameracalibrate: wrote " << (folder / "cameraCalibration.json").string() << "\n";
  if(setup.settings.openingAngles)
  {
    CameraIntrinsics intrinsics = c.intrinsics;
    CameraInfo& info = upper ? intrinsics.upper : intrinsics.lower;
    info.openingAngleWidth = c.result.calibrated.openingAngleWidth;
    info.openingAngleHeight = c.result.calibrated.openingAngleHeight;
    writeFileAtomically(folder / "cameraIntrinsics.json", configText(origin.str(), intrinsics));
    std::cout << "cameracalibrate: wrote " << (folder / "cameraIntrinsics.json").string() << "\n";
  }
  return exitSuccess;
}
} // namespace

int main(int argc, char** argv)
{
  return runApp(argc, argv, usage, calibrate);
}
