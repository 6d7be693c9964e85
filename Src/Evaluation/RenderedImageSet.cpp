#include "Evaluation/RenderedImageSet.h"

#include "Framework/AtomicFile.h"
#include "Framework/ConfigError.h"
#include "Libs/Math/Angle.h"
#include "Platform/Import/ImageFile.h"
#include "Platform/Import/LogImport.h"
#include "Simulator/Renderer.h"
#include "Simulator/RobotPlacement.h"
#include "Simulator/Scene.h"
#include "Simulator/World.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <random>

namespace tessera
{
void RenderedImageSetSetup::validate() const
{
  const auto fail = [](const std::string& key, const std::string& message)
  { throw ConfigError("rendered image set: key '" + key + "': " + message); };
  if(folder.empty())
    fail("folder", "name the folder the images go to");
  if(poses < 1 || poses > 100000)
    fail("poses", "expected 1 to 100000");
  if(!(headYawRange >= 0.f && headYawRange <= 2.1f))
    fail("headYawRange", "expected 0 to 2.1 rad (the NAO's head yaw limit)");
  if(format != "jpg" && format != "png")
    fail("format", "expected \"jpg\" or \"png\", got \"" + format + "\"");
  if(!(headPitchLow >= -0.672f && headPitchHigh <= 0.5149f && headPitchLow <= headPitchHigh))
    fail("headPitch", "expected -0.672 <= low <= high <= 0.5149 rad (the NAO's head pitch limits)");
  for(const float offset : {cameraOffset.tilt, cameraOffset.roll, cameraOffset.pan})
    if(!(std::abs(offset) <= 0.5f))
      fail("cameraOffset", "expected angles within +-0.5 rad");
  for(const float angle : {openingAngleWidth, openingAngleHeight})
    if(!(angle >= 0.f && angle < 3.f))
      fail("openingAngles", "expected 0 (the model's) or an angle below 3 rad");
  if(jpegQuality < 1 || jpegQuality > 100)
    fail("jpegQuality", "expected 1 to 100, got " + std::to_string(jpegQuality));
}

int writeRenderedImageSet(const RenderedImageSetSetup& setup)
{
  setup.validate();
  const Scene scene = loadScene(setup.scene, {}, setup.config.root);
  const Config config = Config::fromOptions(setup.config, scene.location);
  RobotDimensions dimensions;
  config.loadInto("robotDimensions", dimensions);
  CameraIntrinsics intrinsics;
  config.loadInto("cameraIntrinsics", intrinsics);
  const CameraInfo& info = intrinsics.upper;
  CameraInfo lens = info; // what the camera really sees through
  if(setup.openingAngleWidth > 0.f)
    lens.openingAngleWidth = setup.openingAngleWidth;
  if(setup.openingAngleHeight > 0.f)
    lens.openingAngleHeight = setup.openingAngleHeight;
  const NaoVersion nao = config.selection().robot == "V6" ? NaoVersion::v6 : NaoVersion::v5;

  World world(scene, dimensions);
  Renderer renderer(scene, dimensions);
  std::filesystem::create_directories(setup.folder);
  std::unique_ptr<LogWriter> log;
  if(!setup.log.empty())
    log = std::make_unique<LogWriter>(
        setup.log, importedLogHeader(config.selection().robot, config.selection().location,
                                     {{"app", "simshot"}, {"scene", setup.scene.string()}, {"seed", setup.seed}}));

  std::mt19937 random(setup.seed);
  const float length = scene.field.fieldLength, width = scene.field.fieldWidth;
  std::uniform_real_distribution<float> x(-length / 2.f, length / 2.f), y(-width / 2.f, width / 2.f), angle(-pi, pi),
      yaw(-setup.headYawRange, setup.headYawRange), pitch(setup.headPitchLow, setup.headPitchHigh);
  std::string table = imageTableHeader() + "\n";
  Image image;
  std::vector<std::uint8_t> rgb;
  for(int k = 0; k < setup.poses; ++k)
  {
    // Drawn one by one: the order of a constructor's arguments is the compiler's.
    const float a = angle(random), px = x(random), py = y(random), headYaw = yaw(random);
    // Drawn only when it varies, so that the sets of fixed pitch stay as they were.
    const float headPitch = setup.headPitchLow < setup.headPitchHigh ? pitch(random) : setup.headPitchLow;
    const Pose2f pose(a, px, py); // the team's field frame
    RobotPlacement placement;
    placement.team = setup.team;
    placement.number = setup.number;
    placement.pose = setup.team == 2 ? pose.mirrored() : pose;
    placement.head = RobotPlacement::Head{headYaw, headPitch};
    const int index = placement.apply(world);
    if(setup.offCamera)
      world.robots()[static_cast<std::size_t>(index)].mount.upperCamera = setup.cameraOffset;

    const Eigen::Isometry3f torso = world.torsoInRobot(index);
    const Eigen::Matrix3f r = torso.rotation();
    ImageRow row;
    row.line = k + 2;
    row.time = k / 30.0;
    row.pose = pose;
    row.headYaw = world.robots()[static_cast<std::size_t>(index)].headYaw;
    row.headPitch = world.robots()[static_cast<std::size_t>(index)].headPitch;
    // Roll and pitch as an inertial unit reads them off the torso's rotation (Ry(pitch) * Rx(roll)).
    row.torsoRoll = std::atan2(-r(1, 2), std::hypot(r(0, 2), r(2, 2))) + 0.f; // + 0: no "-0" in the table
    row.torsoPitch = std::atan2(r(0, 2), r(2, 2));
    row.hipHeight = torso.translation().z();
    row.camera = CameraId::upper;
    row.nao = nao;

    char name[32];
    std::snprintf(name, sizeof name, "%05d.%s", k, setup.format.c_str());
    row.image = setup.folder / name;
    const RenderState state = world.renderState();
    const Eigen::Isometry3f camera = world.cameraPose(index, true);
    renderer.renderCameraRgb(camera, lens, state, index, rgb);
    writeRgbImage(row.image, rgb, info.width, info.height, setup.jpegQuality);
    if(log)
    {
      renderer.renderCamera(camera, lens, state, index, image);
      log->write(importedFrame(row, image, info, dimensions, k));
    }
    table += imageTableLine(row, name) + "\n";
  }
  writeFileAtomically(setup.folder / "images.csv", table);
  return setup.poses;
}
} // namespace tessera
