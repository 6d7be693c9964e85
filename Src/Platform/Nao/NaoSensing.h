// The NAO platform's part after the camera: with each image, what the body senses at that
// moment (JointAngles, InertialData and TorsoMatrix from LoLA on a V6; head straight and torso
// upright without it), the camera's intrinsics and the platform's clock (FrameInfo, the
// image's time: seconds since the platform started). NaoRobot hands it each V4L2 frame; a
// host without a camera device (the tests) hands it images of its own, the rest unchanged.
#pragma once

#include "Framework/Blackboard.h"
#include "Platform/Nao/LolaBody.h"
#include "Representations/Configuration/RobotDimensions.h"
#include "Representations/Infrastructure/CameraInfo.h"

#include <cstdint>
#include <memory>
#include <string>

namespace tessera
{
struct NaoPlatformParameters;

/** Seconds of the steady clock (CLOCK_MONOTONIC on Linux, V4L2's frame stamps). */
double steadySeconds();

class NaoSensing
{
public:
  /**
   * Platform time 0 is `start` (steadySeconds(), taken before the cameras start streaming);
   * with `lola`, connects to LoLA at the parameters' socket (an error naming it if it cannot).
   */
  NaoSensing(const NaoPlatformParameters& parameters, const CameraIntrinsics& intrinsics,
             const RobotDimensions& dimensions, bool lola, double start);

  /**
   * The blackboard's Image, just taken by `camera` and stamped with seconds of CLOCK_MONOTONIC
   * (0: unknown, then now), restamped in platform time; beside it CameraInfo, FrameInfo,
   * JointAngles, InertialData, TorsoMatrix and OdometryData (which never moves: no motion engine).
   */
  void write(Blackboard& blackboard, CameraId camera);
  /** Passes HeadMotionRequest (if the blackboard has one) to the body. */
  void applyRequests(const Blackboard& blackboard);

  /** Seconds since 1970 (the system clock) at platform time 0: what joins a log to wall-clock times. */
  double epochAtStart() const { return epochAtStart_; }
  bool hasBody() const { return body != nullptr; }

private:
  float fallenAngle;
  CameraIntrinsics intrinsics;
  RobotDimensions dimensions;
  std::unique_ptr<LolaBody> body;
  std::int64_t frames = 0;
  double start = 0.0; // steady clock seconds at start; platform times count from here
  double epochAtStart_ = 0.0;
};
} // namespace tessera
