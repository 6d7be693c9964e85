// Camera calibration on the images of a log taken at known poses (logimport's, a simulator's,
// or a robot's own recording): each image of the chosen camera goes through the perception
// (ColourTable, FieldBoundary, LinePerceptor) with the camera as the configuration has it,
// its field-line points are taken back into the image, and Tools/Calibration fits the
// camera's tilt and roll (and opening angles) to bring them onto the markings. The
// cameracalibrate app writes the result; compasseval --log --calibrate reports it.
#pragma once

#include "Evaluation/LogPoses.h"
#include "Framework/Config.h"
#include "Tools/Calibration/CameraCalibrationFit.h"

#include <filesystem>
#include <string>

namespace tessera
{
class LogReader;

struct LogCalibrationSetup
{
  std::filesystem::path log;
  std::filesystem::path configRoot = "Config";
  std::string robot, location; // "": the log's
  CameraId camera = CameraId::upper;
  CameraCalibrationSettings settings;
  PoseTableSource truth; // a table of true poses joined by time; none: the log's own

  /** The log named, the settings' ranges; the key named in the error. */
  void validate() const;
};

/** The calibration and what it started from. */
struct LogCalibration
{
  std::string log, robot, location, truth;
  CameraCalibrationResult result;
  CameraCalibration configured; // the robot's cameraCalibration.json as the configuration has it
  CameraIntrinsics intrinsics;  // its cameraIntrinsics.json
};
TESSERA_SERIALIZE(LogCalibration, log, robot, location, truth, result, configured, intrinsics)

/** The configuration a calibration of a log uses: its robot and location (the setup's, else the header's). */
Config calibrationConfig(const LogReader& reader, const LogCalibrationSetup& setup);

/**
 * The log's (named `logName` in errors) images of `camera` at their known poses with the pixels the perception finds on
 * field lines, under `config`'s camera calibration and the logged camera intrinsics.
 */
std::vector<CalibrationImage> calibrationImages(const LogReader& reader, const std::string& logName,
                                                const PosedFrames& frames, const Config& config, CameraId camera);

/** Reads the log, finds the points and fits; an error names the file, the key or why the fit was refused. */
LogCalibration calibrateFromLog(const LogCalibrationSetup& setup);

/** The fitted values with their standard errors, the residuals before and after, the images left out. */
std::string logCalibrationText(const LogCalibration& calibration);
} // namespace tessera
