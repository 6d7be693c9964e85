#include "Evaluation/LogCompassEvaluation.h"

#include "Evaluation/CompassEvaluation.h"
#include "Evaluation/LogCalibration.h"
#include "Framework/ConfigError.h"
#include "Framework/Cycle.h"
#include "Libs/Math/Angle.h"
#include "Platform/Log/LogFile.h"
#include "Platform/Log/Logger.h"
#include "Representations/Infrastructure/GroundTruthRobotPose.h"
#include "Representations/Modeling/OrientationPDF.h"
#include "Representations/Modeling/RobotPose.h"
#include "Representations/Modeling/SideConfidence.h"
#include "Representations/Perception/BackgroundTiles.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>

namespace tessera
{
void LogCompassSetup::validate() const
{
  const auto fail = [](const std::string& key, const std::string& message)
  { throw ConfigError("compass evaluation of a log: key '" + key + "': " + message); };
  if(log.empty())
    fail("log", "name a log file");
  if(folds < 0 || folds == 1)
    fail("folds", "expected 2 or more (or 0: leave one out), got " + std::to_string(folds) +
                      ": one fold would learn from no image");
  if(minTiles < 1)
    fail("minTiles", "must be at least 1");
  if(!wall.is_null() && !wall.is_object())
    fail("wall", "expected the parameters of backgroundWallProvider.json as a JSON object");
  try
  {
    truth.validate();
    calibration.validate();
  }
  catch(const ValueError& e)
  {
    throw ConfigError(std::string("compass evaluation of a log: ") + e.what());
  }
}

int foldOf(std::size_t index, std::size_t count, int folds)
{
  return static_cast<int>(index * static_cast<std::size_t>(folds) / count);
}

namespace
{
// What the compass chain reads of a frame; the pose and side confidence are set by the evaluation.
const std::vector<std::string> cameraData = {"Image", "CameraInfo", "JointAngles", "TorsoMatrix", "FrameInfo"};

/** The camera each image is judged with: as configured, or as calibrated on the log. */
struct Cameras
{
  std::vector<CameraCalibrationResult> calibrations; // empty: as configured

  /** The logged CameraInfo with the calibrated opening angles. */
  void apply(CameraInfo& info) const
  {
    for(const CameraCalibrationResult& c : calibrations)
      if(c.camera == info.camera)
      {
        info.openingAngleWidth =
            c.calibrated.openingAngleWidth > 0.f ? c.calibrated.openingAngleWidth : info.openingAngleWidth;
        info.openingAngleHeight =
            c.calibrated.openingAngleHeight > 0.f ? c.calibrated.openingAngleHeight : info.openingAngleHeight;
      }
  }
};

/** Runs the chain on `frame` believing `belief`; learning only if `learn`. */
void look(Cycle& cycle, const LogFrame& frame, const Pose2f& belief, bool learn, const std::string& logName,
          const Cameras& cameras)
{
  applyLogFrame(frame, cameraData, cycle.blackboard(), logName);
  cameras.apply(cycle.blackboard().provide<CameraInfo>());
  cycle.blackboard().provide<RobotPose>() = RobotPose{belief, Eigen::Matrix3f::Identity(), true, 1.f, 0.0};
  // Below any learning gate while judging, as compasseval's rendered frames.
  cycle.blackboard().provide<SideConfidence>().confidence = learn ? 1.f : 0.5f;
  cycle.run();
}

/**
 * Each image's field-line residual, by frame number; with `calibrate`, each camera that took
 * images is calibrated on them first (into e.calibrations) and the residual is also the calibrated one's.
 */
std::map<std::int64_t, ImageFit> measureMarkings(const LogReader& reader, const PosedFrames& posed,
                                                 const LogCompassSetup& setup, LogCompassEvaluation& e)
{
  LogCalibrationSetup calibration;
  calibration.log = setup.log;
  calibration.configRoot = setup.configRoot;
  calibration.robot = e.robot;
  calibration.location = e.location;
  const Config config = calibrationConfig(reader, calibration);
  CalibratedCamera configured;
  config.loadInto("cameraCalibration", configured.calibration);
  FieldDimensions fieldDimensions;
  config.loadInto("fieldDimensions", fieldDimensions);
  RobotDimensions dimensions;
  config.loadInto("robotDimensions", dimensions);
  const FieldModel field(fieldDimensions);
  std::map<std::int64_t, ImageFit> fits;
  for(const CameraId camera : {CameraId::upper, CameraId::lower})
  {
    const std::vector<CalibrationImage> images = calibrationImages(reader, setup.log.string(), posed, config, camera);
    if(images.empty())
      continue;
    if(setup.calibrate)
    {
      e.calibrations.push_back(calibrateCamera(images, field, dimensions, configured, setup.calibration));
      for(const ImageFit& f : e.calibrations.back().images)
        fits[f.frame] = f;
    }
    else
      for(const CalibrationImage& image : images)
        fits[image.frame] =
            imageFit(image, field, dimensions, configured, configured, setup.calibration.minImagePoints);
  }
  return fits;
}

/** The compass's cameraCalibration: the configured one with each calibrated camera's corrections. */
nlohmann::json calibratedCameras(const Config& config, const std::vector<CameraCalibrationResult>& calibrations)
{
  CameraCalibration merged;
  config.loadInto("cameraCalibration", merged);
  for(const CameraCalibrationResult& c : calibrations)
  {
    const bool upper = c.camera == CameraId::upper;
    (upper ? merged.upperCamera : merged.lowerCamera) = c.calibrated.calibration.camera(upper);
  }
  return merged;
}

FoldSummary summarize(const std::vector<ImageJudgement>& images)
{
  FoldSummary s;
  std::vector<double> errors;
  int ten = 0, twenty = 0, rejected = 0, recognized = 0;
  for(const ImageJudgement& j : images)
  {
    ++s.images;
    if(!j.judged)
      continue;
    ++s.judged;
    s.tiles += j.tiles;
    errors.push_back(j.peakError);
    ten += j.peakError <= 10.0 ? 1 : 0;
    twenty += j.peakError <= 20.0 ? 1 : 0;
    rejected += j.mirrorRejected ? 1 : 0;
    recognized += j.mirrorRecognized ? 1 : 0;
  }
  const double n = std::max(s.judged, 1);
  s.withinTen = ten / n;
  s.withinTwenty = twenty / n;
  s.mirrorRejected = rejected / n;
  s.mirrorRecognized = recognized / n;
  s.tiles /= n;
  s.peakError = quantiles(errors);
  return s;
}

FoldSpread spread(const std::vector<FoldSummary>& folds, double FoldSummary::*share)
{
  FoldSpread s;
  std::vector<double> values;
  for(const FoldSummary& f : folds)
    if(f.judged > 0)
      values.push_back(f.*share);
  s.folds = static_cast<int>(values.size());
  if(values.empty())
    return s;
  double sum = 0.0, squares = 0.0;
  for(const double v : values)
    sum += v;
  s.mean = sum / values.size();
  for(const double v : values)
    squares += (v - s.mean) * (v - s.mean);
  s.sd = values.size() > 1 ? std::sqrt(squares / (values.size() - 1)) : 0.0;
  s.min = *std::min_element(values.begin(), values.end());
  s.max = *std::max_element(values.begin(), values.end());
  return s;
}
} // namespace

LogCompassEvaluation evaluateCompassOnLog(const LogCompassSetup& setup)
{
  setup.validate();
  const LogReader reader(setup.log);
  if(!reader.damage().empty())
    throw LogError(reader.damage());
  const LogHeader& header = reader.header();
  const auto setting = [&](const std::string& key, const std::string& chosen)
  { return !chosen.empty() ? chosen : header.settings.value(key, std::string("Default")); };

  LogCompassEvaluation e;
  e.log = setup.log.string();
  e.robot = setting("robot", setup.robot);
  e.location = setting("location", setup.location);
  const PosedFrames posed = posedFrames(reader, cameraData, setup.truth);
  e.truth = posed.truth;
  e.skippedFrames = posed.skipped;
  e.unposedFrames = posed.unposed;
  const std::vector<PosedFrame>& images = posed.frames;
  if(images.size() < 2)
    throw LogError(setup.log.string() + ": " + std::to_string(images.size()) +
                   " frames with an image, camera data and " + e.truth + "; cross-validation needs at least 2");
  e.folds = setup.folds == 0 ? static_cast<int>(images.size()) : std::min<int>(setup.folds, images.size());

  Config config = compassConfig(setup.configRoot, {e.robot, e.location, "Replay"}, setup.wall);
  const std::map<std::int64_t, ImageFit> markings = measureMarkings(reader, posed, setup, e);
  Cameras cameras{e.calibrations};
  if(setup.calibrate)
    config.setOverride("cameraCalibration", calibratedCameras(config, e.calibrations));
  e.wall = wallParameters(config, setup.wall);
  const ModulesConfig modules = ModulesConfig::load(config);
  const std::string logName = setup.log.string();
  for(int fold = 0; fold < e.folds; ++fold)
  {
    Cycle cycle(config, modules);
    for(std::size_t i = 0; i < images.size(); ++i)
      if(foldOf(i, images.size(), e.folds) != fold)
        look(cycle, reader.frame(images[i].index), images[i].pose, true, logName, cameras);
    std::vector<ImageJudgement> judged;
    for(std::size_t i = 0; i < images.size(); ++i)
    {
      if(foldOf(i, images.size(), e.folds) != fold)
        continue;
      const LogFrame frame = reader.frame(images[i].index);
      const Pose2f& truth = images[i].pose;
      ImageJudgement j;
      j.image = i;
      j.frame = images[i].frame;
      j.fold = fold;
      if(const auto m = markings.find(j.frame); m != markings.end())
      {
        j.linePoints = m->second.points;
        j.markingsBefore = m->second.medianBefore;
        j.markingsAfter = setup.calibrate ? m->second.medianAfter : 0.0;
      }
      look(cycle, frame, truth, false, logName, cameras);
      const OrientationPDF right = cycle.blackboard().get<OrientationPDF>();
      j.tiles = static_cast<int>(cycle.blackboard().get<BackgroundTiles>().tiles.size());
      j.judged = right.isValid && j.tiles >= setup.minTiles;
      if(j.judged)
      {
        j.peakError = radToDeg(angleDistance(right.peak, truth.rotation));
        j.mirrorRejected = right.mirroredProbability < 0.5f;
        look(cycle, frame, truth.mirrored(), false, logName, cameras);
        j.mirrorRecognized = cycle.blackboard().get<OrientationPDF>().mirroredProbability > 0.5f;
      }
      judged.push_back(j);
    }
    e.perFold.push_back(summarize(judged));
    e.images.insert(e.images.end(), judged.begin(), judged.end());
  }
  e.all = summarize(e.images);
  e.withinTen = spread(e.perFold, &FoldSummary::withinTen);
  e.withinTwenty = spread(e.perFold, &FoldSummary::withinTwenty);
  e.mirrorRejected = spread(e.perFold, &FoldSummary::mirrorRejected);
  e.mirrorRecognized = spread(e.perFold, &FoldSummary::mirrorRecognized);
  return e;
}

std::string logCompassEvaluationText(const LogCompassEvaluation& e)
{
  std::ostringstream out;
  out << std::fixed << std::setprecision(1);
  out << e.log << ": robot " << e.robot << ", location " << e.location << ", wall " << e.wall.dump() << ", truth "
      << e.truth << ", " << e.folds << " folds of consecutive images\n";
  for(const ImageJudgement& j : e.images)
  {
    out << "  image " << j.image << " (frame " << j.frame << ", fold " << j.fold << "): " << j.tiles << " tiles";
    if(j.judged)
      out << ", peak error " << j.peakError << " deg, mirror " << (j.mirrorRejected ? "rejected" : "NOT rejected")
          << ", mirrored belief " << (j.mirrorRecognized ? "recognized" : "NOT recognized");
    else
      out << ", not judged";
    if(j.linePoints > 0)
    {
      out << "; markings " << j.linePoints << " points, " << j.markingsBefore << " px";
      if(!e.calibrations.empty())
        out << " -> " << j.markingsAfter << " px calibrated";
    }
    out << "\n";
  }
  for(const CameraCalibrationResult& c : e.calibrations)
  {
    out << "camera " << enumName(c.camera) << " calibrated on " << c.imagesUsed << " images (" << c.points
        << " field-line points):";
    for(const FittedValue& v : c.values)
      out << " " << v.name << " " << std::setprecision(2) << radToDeg(static_cast<float>(v.value)) << " +- "
          << radToDeg(static_cast<float>(v.standardError)) << " deg";
    out << "; residual median " << c.medianBefore << " -> " << c.medianAfter << " px, p90 " << c.p90Before << " -> "
        << c.p90After << " px\n"
        << std::setprecision(1);
  }
  const auto percent = [&](const char* name, double share, const FoldSpread& s)
  {
    out << "  " << name << " " << 100.0 * share << " % (over " << s.folds << " folds: mean " << 100.0 * s.mean
        << " %, sd " << 100.0 * s.sd << ", " << 100.0 * s.min << " to " << 100.0 * s.max << " %)\n";
  };
  out << e.all.judged << " of " << e.all.images << " images judged (" << e.all.tiles << " tiles on average";
  if(e.skippedFrames > 0)
    out << "; " << e.skippedFrames << " frames without an image or pose skipped";
  if(e.unposedFrames > 0)
    out << "; " << e.unposedFrames << " frames without a pose in the truth table skipped";
  out << "); peak error median " << e.all.peakError.median << " deg, p95 " << e.all.peakError.p95 << " deg\n";
  percent("peak within 10 deg     ", e.all.withinTen, e.withinTen);
  percent("peak within 20 deg     ", e.all.withinTwenty, e.withinTwenty);
  percent("mirror rejected        ", e.all.mirrorRejected, e.mirrorRejected);
  percent("mirror recognized      ", e.all.mirrorRecognized, e.mirrorRecognized);
  return out.str();
}
} // namespace tessera
