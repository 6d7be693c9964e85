#include "Platform/Nao/NaoRobot.h"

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
    : parameters(parameters), options(options)
{
  if(options.cameras.empty())
    throw CameraError("NAO platform: no camera selected");
  const double start = steadySeconds();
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
  sensing = std::make_unique<NaoSensing>(parameters, intrinsics, dimensions, options.lola, start);
}

std::string NaoRobot::describe() const
{
  std::ostringstream text;
  for(const auto& camera : cameras)
    text << "camera " << (camera->settings().camera == CameraId::upper ? "upper" : "lower") << " "
         << camera->settings().device << " " << camera->settings().width << "x" << camera->settings().height
         << " YUYV; ";
  text << (sensing->hasBody() ? "LoLA at " + parameters.lolaSocket
                              : std::string("no LoLA (head straight, robot upright)"));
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
  sensing->write(blackboard, camera.settings().camera);
}

void NaoRobot::applyRequests(const Blackboard& blackboard)
{
  sensing->applyRequests(blackboard);
}
} // namespace tessera
