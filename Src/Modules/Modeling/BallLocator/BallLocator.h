// Provides the BallModel (ball position and velocity in the robot frame) from BallPercept,
// OdometryData and FrameInfo: a Kalman filter on (position, velocity) that moves the ball
// with the robot's own motion (odometry), lets it roll with constant deceleration, and
// corrects it with each percept. A percept too far from the prediction to be the same
// ball (kicked, or the model was stale) starts the filter afresh.
#pragma once

#include "Framework/Module.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Modeling/BallModel.h"
#include "Representations/MotionControl/OdometryData.h"
#include "Representations/Perception/BallPercept.h"

#include <Eigen/Core>
#include <optional>

namespace tessera
{
struct BallLocatorParameters
{
  float accelerationDeviation = 1.f;          // m/s^2: unmodelled kicks and pushes (process noise)
  float deceleration = 0.7f;                  // m/s^2 of a freely rolling ball (the simulator's carpet)
  float measurementDeviation = 0.03f;         // m at the robot
  float measurementDeviationPerMetre = 0.05f; // m more per metre of distance
  float initialVelocityDeviation = 1.f;       // m/s, when the filter starts from one percept
  // squared Mahalanobis distance (2 dof, 0.1%) beyond which a percept restarts it
  float gate = 13.8f;
  float validFor = 2.f; // s after the last percept that the model is valid
  float maxSpeed = 8.f; // m/s; faster is a bad estimate

  /** Deviations and times >= 0; the gate and the top speed > 0. */
  void validate() const;
};
TESSERA_SERIALIZE(BallLocatorParameters, accelerationDeviation, deceleration, measurementDeviation,
                  measurementDeviationPerMetre, initialVelocityDeviation, gate, validFor, maxSpeed)

class BallLocator : public Module
{
  Requires<BallPercept> ballPercept{this};
  Requires<OdometryData> odometryData{this};
  Requires<FrameInfo> frameInfo{this};
  Provides<BallModel> ballModel{this};
  Parameters<BallLocatorParameters> parameters{this};

public:
  void update() override;

  /** Covariance of (x, y, vx, vy), robot frame. */
  const Eigen::Matrix4f& covariance() const { return P; }

private:
  void start(const Eigen::Vector2f& position, float measurementVariance);

  Eigen::Vector4f x = Eigen::Vector4f::Zero();
  Eigen::Matrix4f P = Eigen::Matrix4f::Identity();
  bool started = false;
  std::optional<Pose2f> lastOdometry;
  std::optional<double> lastTime;
};
} // namespace tessera
