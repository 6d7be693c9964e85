#include "Platform/Import/LogImport.h"

#include "Framework/Validation.h"
#include "Platform/Import/ImageFile.h"
#include "Platform/Nao/NaoSensors.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Infrastructure/GroundTruthRobotPose.h"
#include "Representations/Infrastructure/InertialData.h"
#include "Representations/Infrastructure/JointAngles.h"
#include "Representations/Modeling/RobotPose.h"
#include "Representations/Modeling/SideConfidence.h"

namespace tessera
{
LogFrame importedFrame(const ImageRow& row, Image image, const CameraInfo& model, const RobotDimensions& dimensions,
                       std::int64_t frame)
{
  // A picture taken at another resolution than the model's (a V6 at 1280 x 960) is the same
  // lens binned otherwise: the opening angles stay.
  CameraInfo info = model;
  info.camera = row.camera;
  info.width = image.width;
  info.height = image.height;
  info.validate();
  image.camera = row.camera;
  image.timestamp = row.time;

  const InertialData inertial{row.torsoRoll, row.torsoPitch, false, row.time};
  TorsoMatrix torso = torsoMatrixFromInertial(inertial, dimensions);
  if(row.hipHeight)
    torso.pose.translation().z() = *row.hipHeight;

  LogFrame out;
  out.frame = frame;
  nlohmann::json& r = out.representations;
  r["Image"] = image;
  r["CameraInfo"] = info;
  r["JointAngles"] = JointAngles{row.headYaw, row.headPitch, row.time};
  r["InertialData"] = inertial;
  r["TorsoMatrix"] = torso;
  r["FrameInfo"] = FrameInfo{row.time, frame};
  r["RobotPose"] = RobotPose{row.pose, Eigen::Matrix3f::Identity() * 1e-6f, true, 1.f, row.time};
  r["SideConfidence"] = SideConfidence{1.f};
  r["GroundTruthRobotPose"] = GroundTruthRobotPose{row.pose, true, row.time};
  return out;
}

LogHeader importedLogHeader(const std::string& robot, const std::string& location, const nlohmann::json& recordedWith)
{
  LogHeader header;
  header.representations = {"Image",     "CameraInfo", "JointAngles",    "InertialData",        "TorsoMatrix",
                            "FrameInfo", "RobotPose",  "SideConfidence", "GroundTruthRobotPose"};
  // The pose is the table's, so a replay reruns the compass on it (the Replay scenario).
  header.settings = {{"robot", robot}, {"location", location}, {"scenario", "Replay"}, {"replayScenario", "Replay"}};
  header.recordedWith = recordedWith;
  return header;
}

void LogImportSetup::validate() const
{
  if(table.empty())
    throw ValueError("table", "name the CSV table of the images");
  if(out.empty())
    throw ValueError("out", "name the log to write");
  checkFinite("headingOffset", options.headingOffset);
  checkCount("compressionLevel", compressionLevel, 0, maxImageCompressionLevel);
}

LogImportResult importImageLog(const LogImportSetup& setup)
{
  setup.validate();
  const std::vector<ImageRow> rows = readImageTable(setup.table, setup.options);
  for(const ImageRow& row : rows)
    if(row.nao != rows.front().nao)
      throw ImportError(setup.table.string() + ":" + std::to_string(row.line) + ": column 'nao': " + enumName(row.nao) +
                        ", but line " + std::to_string(rows.front().line) + " says " + enumName(rows.front().nao) +
                        "; one log holds one robot, import them separately");
  LogImportResult result;
  result.robot = setup.robot.empty() ? cameraModelRobot(rows.front().nao) : setup.robot;
  const Config config = Config::fromRoot(setup.configRoot, {result.robot, setup.location, "Replay"});
  CameraIntrinsics intrinsics;
  config.loadInto("cameraIntrinsics", intrinsics);
  RobotDimensions dimensions;
  config.loadInto("robotDimensions", dimensions);

  const nlohmann::json recordedWith = {{"app", "logimport"},
                                       {"table", setup.table.string()},
                                       {"nao", enumName(rows.front().nao)},
                                       {"degrees", setup.options.degrees},
                                       {"flipX", setup.options.flipX},
                                       {"flipY", setup.options.flipY},
                                       {"headingOffset", setup.options.headingOffset}};
  refuseToOverwrite(setup.table, setup.out);
  if(!setup.out.parent_path().empty())
    std::filesystem::create_directories(setup.out.parent_path());
  const std::filesystem::path part = setup.out.string() + ".part";
  try
  {
    {
      LogWriter writer(part, importedLogHeader(result.robot, setup.location, recordedWith), setup.compressionLevel);
      for(const ImageRow& row : rows)
      {
        const CameraInfo& model = intrinsics[row.camera];
        Image image;
        try
        {
          image = readCameraImage(row.image, model);
        }
        catch(const ImportError& e)
        {
          throw ImportError(setup.table.string() + ":" + std::to_string(row.line) + ": " + e.what());
        }
        writer.write(importedFrame(row, std::move(image), model, dimensions, static_cast<std::int64_t>(result.frames)));
        ++result.frames;
      }
    }
    std::filesystem::rename(part, setup.out);
  }
  catch(...)
  {
    std::error_code ignored;
    std::filesystem::remove(part, ignored);
    throw;
  }
  return result;
}
} // namespace tessera
