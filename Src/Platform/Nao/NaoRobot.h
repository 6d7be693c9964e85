// The real NAO as a platform: before each cycle it writes the next camera image (Image,
// CameraInfo, FrameInfo) and what the body senses at that moment (JointAngles,
// InertialData, TorsoMatrix: from LoLA on a V6), and after it applies HeadMotionRequest.
// There is no motion engine yet, so the body does not walk: its OdometryData stays where it
// started. Nothing writes GameState yet (no GameController client): it keeps its default,
// INITIAL. Where the robot is, the modules say (the SelfLocator).
#pragma once

#include "Framework/Blackboard.h"
#include "Framework/Config.h"
#include "Platform/Nao/LolaBody.h"
#include "Platform/Nao/NaoCamera.h"
#include "Platform/Nao/NaoSensing.h"
#include "Representations/Configuration/RobotDimensions.h"
#include "Representations/Infrastructure/CameraInfo.h"

#include <memory>
#include <string>
#include <vector>

namespace tessera
{
/** The platform's settings (`naoPlatform.json`; these defaults without one). */
struct NaoPlatformParameters
{
  // "" picks the first that exists: /dev/video-top, /dev/video0 (upper);
  // /dev/video-bottom, /dev/video1 (lower). The V6's udev names the cameras video-top/-bottom.
  std::string upperCameraDevice;
  std::string lowerCameraDevice;
  int frameRate = 30;
  int cameraBuffers = 4;
  bool flipUpperCamera = false; // rotate the image by 180 degrees in the sensor
  bool flipLowerCamera = false;
  int cameraTimeout = 1000; // ms without a frame that are an error
  std::string lolaSocket = "/tmp/robocup";
  float headStiffness = 0.6f;
  float bodyStiffness = 0.f; // no motion engine yet: the body stays limp
  float fallenAngle = 0.8f;  // rad of torso roll or pitch beyond which the robot is down

  /** Rates, buffers and the timeout >= 1, stiffnesses in [0, 1], the fallen angle > 0. */
  void validate() const;
};
TESSERA_SERIALIZE(NaoPlatformParameters, upperCameraDevice, lowerCameraDevice, frameRate, cameraBuffers,
                  flipUpperCamera, flipLowerCamera, cameraTimeout, lolaSocket, headStiffness, bodyStiffness,
                  fallenAngle)

struct NaoRobotOptions
{
  std::vector<CameraId> cameras = {CameraId::upper}; // both: alternate upper and lower, a cycle each
  bool lola = true; // false: no joint or inertial sensors (head assumed straight, robot upright)
};

/** The camera device to use: `configured`, or the first of `candidates` that exists (else the last,
 * for the error). */
std::string cameraDevice(const std::string& configured, const std::vector<std::string>& candidates);

class NaoRobot
{
public:
  /** Opens the cameras and connects to LoLA; a device that is missing or refuses is an error naming it. */
  NaoRobot(const NaoPlatformParameters& parameters, const CameraIntrinsics& intrinsics,
           const RobotDimensions& dimensions, const NaoRobotOptions& options);

  /** Waits for the next image and writes the platform's representations. */
  void writeFrame(Blackboard& blackboard);
  /** Passes HeadMotionRequest (if the blackboard has one) to the body. */
  void applyRequests(const Blackboard& blackboard);

  /** The devices in use, for the start-up message. */
  std::string describe() const;
  /** Seconds since 1970 at platform time 0 (NaoSensing). */
  double epochAtStart() const { return sensing->epochAtStart(); }

private:
  NaoPlatformParameters parameters;
  NaoRobotOptions options;
  std::vector<std::unique_ptr<NaoCamera>> cameras;
  std::unique_ptr<NaoSensing> sensing; // the body and the clock
  std::size_t nextCamera = 0;
};
} // namespace tessera
