#include "Platform/Nao/NaoSensing.h"

#include "Platform/Nao/NaoRobot.h"
#include "Platform/Nao/NaoSensors.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Infrastructure/Image.h"
#include "Representations/MotionControl/HeadMotionRequest.h"
#include "Representations/MotionControl/OdometryData.h"

#include <chrono>

namespace tessera
{
double steadySeconds()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

NaoSensing::NaoSensing(const NaoPlatformParameters& parameters, const CameraIntrinsics& intrinsics,
                       const RobotDimensions& dimensions, bool lola, double start)
    : fallenAngle(parameters.fallenAngle), intrinsics(intrinsics), dimensions(dimensions), start(start),
      epochAtStart_(std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count() -
                    (steadySeconds() - start))
{
  if(lola)
    body = std::make_unique<LolaBody>(parameters.lolaSocket,
                                      LolaBodySettings{parameters.headStiffness, parameters.bodyStiffness});
}

void NaoSensing::write(Blackboard& blackboard, CameraId camera)
{
  Image& image = blackboard.provide<Image>();
  // V4L2 stamps frames with CLOCK_MONOTONIC, the steady clock's source on Linux.
  const double time = image.timestamp > 0.0 ? image.timestamp - start : steadySeconds() - start;
  image.timestamp = time;
  blackboard.provide<CameraInfo>() = intrinsics[camera];
  blackboard.provide<FrameInfo>() = FrameInfo{time, frames++};

  InertialData inertial;
  inertial.timestamp = time;
  if(body)
  {
    // The newest body state, at most one LoLA period (12 ms) from the exposure.
    const LolaBody::Reading reading = body->latest();
    blackboard.provide<JointAngles>() = jointAnglesFromLola(reading.sensors, reading.time - start);
    inertial = inertialDataFromLola(reading.sensors, reading.time - start, fallenAngle);
  }
  else
    blackboard.provide<JointAngles>() = JointAngles{0.f, 0.f, time};
  blackboard.provide<InertialData>() = inertial;
  blackboard.provide<TorsoMatrix>() = torsoMatrixFromInertial(inertial, dimensions);
  blackboard.provide<OdometryData>() = OdometryData{Pose2f(), time};
}

void NaoSensing::applyRequests(const Blackboard& blackboard)
{
  if(body && blackboard.contains(representationName<HeadMotionRequest>()))
  {
    const HeadMotionRequest& request = blackboard.get<HeadMotionRequest>();
    body->setHeadTarget({request.yaw, request.pitch, request.speed});
  }
}
} // namespace tessera
