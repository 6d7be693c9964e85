#include "Platform/Nao/NaoRobot.h"

#include "Platform/Nao/NaoSensors.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Infrastructure/Image.h"
#include "Representations/MotionControl/HeadMotionRequest.h"
#include "Representations/MotionControl/OdometryData.h"

#include <chrono>
#include <filesystem>
#include <sstream>

namespace tessera
{
void NaoPlatformParameters::validate() const
{
  checkAtLeast("frameRate", frameRate, 1);
  checkAtLeast("cameraBuffers", cameraBuffers, 1);
  checkAtLeast("cameraTimeout", cameraTimeout, 1);
  checkRange("headStiffness", headStiffness, 0.f, 1.f);
  checkRange("bodyStiffness", bodyStiffness, 0.f, 1.f);
  checkPositive("fallenAngle", fallenAngle);
}

namespace
{
double now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
} // namespace

std::string cameraDevice(const std::string& configured, const std::vector<std::string>& candidates)
{
  if(!configured.empty())
    return configured;
  for(const std::string& candidate : candidates)
  {
    std::error_code error;
    if(std::filesystem::exists(candidate, error))
      return candidate;
  }
  return candidates.back();
}

NaoRobot::NaoRobot(const NaoPlatformParameters& parameters, const CameraIntrinsics& intrinsics,
                   const RobotDimensions& dimensions, const NaoRobotOptions& options)
    : parameters(parameters), intrinsics(intrinsics), dimensions(dimensions), options(options)
{
  if(options.cameras.empty())
    throw CameraError("NAO platform: no camera selected");
  start = now();

  for(const CameraId id : options.cameras)
  {
    const bool upper = id == CameraId::upper;
    NaoCamera::Settings settings;
    settings.device = upper ? cameraDevice(parameters.upperCameraDevice, {"/dev/video-top", "/dev/video0"})
                            : cameraDevice(parameters.lowerCameraDevice, {"/dev/video-bottom", "/dev/video1"});
    settings.camera = id;
    settings.width = intrinsics[id].width;
    settings.height = intrinsics[id].height;
    settings.frameRate = parameters.frameRate;
    settings.buffers = parameters.cameraBuffers;
    settings.flip = upper ? parameters.flipUpperCamera : parameters.flipLowerCamera;
    cameras.push_back(std::make_unique<NaoCamera>(settings));
  }
  if(options.lola)
    body = std::make_unique<LolaBody>(parameters.lolaSocket,
                                      LolaBodySettings{parameters.headStiffness, parameters.bodyStiffness});
}

std::string NaoRobot::describe() const
{
  std::ostringstream text;
  for(const auto& camera : cameras)
    text << "camera " << (camera->settings().camera == CameraId::upper ? "upper" : "lower") << " "
         << camera->settings().device << " " << camera->settings().width << "x" << camera->settings().height
         << " YUYV; ";
  text << (body ? "LoLA at " + parameters.lolaSocket : std::string("no LoLA (head straight, robot upright)"));
  return text.str();
}

void NaoRobot::writeFrame(Blackboard& blackboard)
{
  NaoCamera& camera = *cameras[nextCamera];
  nextCamera = (nextCamera + 1) % cameras.size();
  Image& image = blackboard.provide<Image>();
  if(!camera.capture(image, parameters.cameraTimeout))
    throw CameraError("camera " + std::string(camera.settings().camera == CameraId::upper ? "upper" : "lower") + " (" +
                      camera.settings().device + "): no frame for " + std::to_string(parameters.cameraTimeout) + " ms");
  // V4L2 stamps frames with CLOCK_MONOTONIC, the steady clock's source on Linux.
  const double time = image.timestamp > 0.0 ? image.timestamp - start : now() - start;
  image.timestamp = time;
  blackboard.provide<CameraInfo>() = intrinsics[camera.settings().camera];
  blackboard.provide<FrameInfo>() = FrameInfo{time, frames++};

  InertialData inertial;
  inertial.timestamp = time;
  if(body)
  {
    // The newest body state, at most one LoLA period (12 ms) from the exposure.
    const LolaBody::Reading reading = body->latest();
    blackboard.provide<JointAngles>() = jointAnglesFromLola(reading.sensors, reading.time - start);
    inertial = inertialDataFromLola(reading.sensors, reading.time - start, parameters.fallenAngle);
  }
  else
    blackboard.provide<JointAngles>() = JointAngles{0.f, 0.f, time};
  blackboard.provide<InertialData>() = inertial;
  blackboard.provide<TorsoMatrix>() = torsoMatrixFromInertial(inertial, dimensions);
  blackboard.provide<OdometryData>() = OdometryData{Pose2f(), time};
}

void NaoRobot::applyRequests(const Blackboard& blackboard)
{
  if(body && blackboard.contains(representationName<HeadMotionRequest>()))
  {
    const HeadMotionRequest& request = blackboard.get<HeadMotionRequest>();
    body->setHeadTarget({request.yaw, request.pitch, request.speed});
  }
}
} // namespace tessera
