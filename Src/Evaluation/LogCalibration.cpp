#include "Evaluation/LogCalibration.h"

#include "Evaluation/PerceptionRig.h"
#include "Framework/ConfigError.h"
#include "Framework/Cycle.h"
#include "Libs/Math/Angle.h"
#include "Platform/Log/LogFile.h"
#include "Platform/Log/Logger.h"
#include "Representations/Perception/CameraMatrix.h"
#include "Representations/Perception/LinePercept.h"
#include "Tools/Geometry/Projection.h"

#include <iomanip>
#include <sstream>

namespace tessera
{
void LogCalibrationSetup::validate() const
{
  if(log.empty())
    throw ConfigError("camera calibration of a log: key 'log': name a log file");
  try
  {
    settings.validate();
    truth.validate();
  }
  catch(const ValueError& e)
  {
    throw ConfigError(std::string("camera calibration of a log: ") + e.what());
  }
}

namespace
{
// What the perception reads of a frame: the camera data (no module of it reads the time).
const std::vector<std::string> cameraData = {"Image", "CameraInfo", "JointAngles", "TorsoMatrix"};

/** The perception up to the field lines, on the logged camera data. */
ModulesConfig lineGraph()
{
  std::map<std::string, std::string> providers = PerceptionRig::imageProviders();
  providers["LinePercept"] = "LinePerceptor";
  return ModulesConfig{cameraData, providers, "the camera calibration's perception"};
}
} // namespace

Config calibrationConfig(const LogReader& reader, const LogCalibrationSetup& setup)
{
  const auto setting = [&](const std::string& key, const std::string& chosen)
  { return !chosen.empty() ? chosen : reader.header().settings.value(key, std::string("Default")); };
  const std::string location = setting("location", setup.location);
  if(!std::filesystem::is_directory(setup.configRoot / "Locations" / location))
    throw ConfigError((setup.configRoot / "Locations" / location).string() +
                      ": no such location (available: " + folderNames(setup.configRoot / "Locations") + ")");
  return Config::fromRoot(setup.configRoot, {setting("robot", setup.robot), location, "Default"});
}

std::vector<CalibrationImage> calibrationImages(const LogReader& reader, const std::string& logName,
                                                const PosedFrames& frames, const Config& config, CameraId camera)
{
  Cycle cycle(config, lineGraph());
  std::vector<CalibrationImage> images;
  for(const PosedFrame& posed : frames.frames)
  {
    const LogFrame frame = reader.frame(posed.index);
    if(frame.representations.at("CameraInfo").get<CameraInfo>().camera != camera)
      continue;
    applyLogFrame(frame, cameraData, cycle.blackboard(), logName);
    cycle.run();
    const Blackboard& b = cycle.blackboard();
    CalibrationImage image;
    image.frame = frame.frame;
    image.cameraInfo = b.get<CameraInfo>();
    image.jointAngles = b.get<JointAngles>();
    image.torsoMatrix = b.get<TorsoMatrix>();
    image.pose = posed.pose;
    const CameraMatrix& matrix = b.get<CameraMatrix>();
    // The perceptor's points lie on the ground in the robot frame; the same matrix takes them
    // back to the pixels they were seen at (the middle of each white run, to a fraction of a pixel).
    if(matrix.isValid)
      for(const Eigen::Vector2f& p : b.get<LinePercept>().points)
        if(const std::optional<Eigen::Vector2f> pixel =
               robotToImage(Eigen::Vector3f(p.x(), p.y(), 0.f), matrix, image.cameraInfo))
          image.points.push_back(*pixel);
    images.push_back(std::move(image));
  }
  return images;
}

LogCalibration calibrateFromLog(const LogCalibrationSetup& setup)
{
  setup.validate();
  const LogReader reader(setup.log);
  if(!reader.damage().empty())
    throw LogError(reader.damage());
  const Config config = calibrationConfig(reader, setup);
  LogCalibration c;
  c.log = setup.log.string();
  c.robot = config.selection().robot;
  c.location = config.selection().location;
  config.loadInto("cameraCalibration", c.configured);
  config.loadInto("cameraIntrinsics", c.intrinsics);
  FieldDimensions fieldDimensions;
  config.loadInto("fieldDimensions", fieldDimensions);
  RobotDimensions dimensions;
  config.loadInto("robotDimensions", dimensions);

  const PosedFrames frames = posedFrames(reader, cameraData, setup.truth);
  c.truth = frames.truth;
  const std::vector<CalibrationImage> images =
      calibrationImages(reader, setup.log.string(), frames, config, setup.camera);
  if(images.empty())
    throw CalibrationError(setup.log.string() + ": no frame with an image of camera " + enumName(setup.camera) +
                           ", camera data and a pose (" + frames.truth + ")");
  // The logged opening angles are the start: the camera model the log was taken with.
  c.result =
      calibrateCamera(images, FieldModel(fieldDimensions), dimensions, CalibratedCamera{c.configured}, setup.settings);
  return c;
}

std::string logCalibrationText(const LogCalibration& c)
{
  const CameraCalibrationResult& r = c.result;
  std::ostringstream out;
  out << std::fixed << std::setprecision(3);
  out << c.log << ": camera " << enumName(r.camera) << " of robot " << c.robot << ", location " << c.location
      << ", poses from " << c.truth << "\n";
  for(const ImageFit& f : r.images)
  {
    out << "  frame " << f.frame << ": " << f.points << " field-line points";
    if(f.used)
      out << ", median " << std::setprecision(2) << f.medianBefore << " px before, " << f.medianAfter << " px after"
          << std::setprecision(3);
    else
      out << ", too few: not used";
    out << "\n";
  }
  out << r.imagesUsed << " of " << r.images.size() << " images used, " << r.points << " points, " << r.iterations
      << " iterations\n";
  for(const FittedValue& v : r.values)
    out << "  " << std::left << std::setw(19) << v.name << std::right << " " << radToDeg(static_cast<float>(v.start))
        << " deg -> " << radToDeg(static_cast<float>(v.value)) << " deg (+- "
        << radToDeg(static_cast<float>(v.standardError)) << ")\n";
  out << std::setprecision(2) << "residual median " << r.medianBefore << " px before, " << r.medianAfter
      << " px after; p90 " << r.p90Before << " px before, " << r.p90After << " px after\n";
  return out.str();
}
} // namespace tessera
