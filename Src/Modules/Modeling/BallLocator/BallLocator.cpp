#include "Modules/Modeling/BallLocator/BallLocator.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace tessera
{
void BallLocatorParameters::validate() const
{
  checkNonNegative("accelerationDeviation", accelerationDeviation);
  checkNonNegative("deceleration", deceleration);
  checkNonNegative("measurementDeviation", measurementDeviation);
  checkNonNegative("measurementDeviationPerMetre", measurementDeviationPerMetre);
  checkNonNegative("initialVelocityDeviation", initialVelocityDeviation);
  checkPositive("gate", gate);
  checkNonNegative("validFor", validFor);
  checkPositive("maxSpeed", maxSpeed);
}

void BallLocator::start(const Eigen::Vector2f& position, float measurementVariance)
{
  const float v = parameters->initialVelocityDeviation * parameters->initialVelocityDeviation;
  x << position, 0.f, 0.f;
  P = Eigen::Vector4f(measurementVariance, measurementVariance, v, v).asDiagonal();
  started = true;
}

void BallLocator::update()
{
  const BallLocatorParameters& p = *parameters;
  const double time = frameInfo->time;
  const float dt = lastTime ? std::clamp(static_cast<float>(time - *lastTime), 0.f, 1.f) : 0.f;
  lastTime = time;
  const Pose2f offset = lastOdometry ? lastOdometry->inverse() * odometryData->odometry : Pose2f();
  lastOdometry = odometryData->odometry;

  if(started)
  {
    // The robot moved by `offset`: the ball, fixed on the field, moves the other way in its frame.
    const Pose2f back = offset.inverse();
    const Eigen::Matrix2f r = back.rotationMatrix();
    x.head<2>() = back * Eigen::Vector2f(x.head<2>());
    x.tail<2>() = r * Eigen::Vector2f(x.tail<2>());
    Eigen::Matrix4f rotate = Eigen::Matrix4f::Zero();
    rotate.topLeftCorner<2, 2>() = r;
    rotate.bottomRightCorner<2, 2>() = r;
    P = rotate * P * rotate.transpose();

    // Rolling: constant velocity over the step, then the speed reduced by the deceleration.
    Eigen::Matrix4f F = Eigen::Matrix4f::Identity();
    F(0, 2) = F(1, 3) = dt;
    const float speed = x.tail<2>().norm();
    if(speed > 0.f)
    {
      // Decelerating uniformly, stopping if the step is long enough.
      const Eigen::Vector2f direction = x.tail<2>() / speed;
      const float stopTime = p.deceleration > 0.f ? speed / p.deceleration : dt;
      const float rolled = std::min(dt, stopTime);
      x.head<2>() += direction * (speed * rolled - 0.5f * p.deceleration * rolled * rolled);
      x.tail<2>() = direction * std::max(0.f, speed - p.deceleration * dt);
    }
    const float a2 = p.accelerationDeviation * p.accelerationDeviation;
    Eigen::Matrix<float, 4, 2> G = Eigen::Matrix<float, 4, 2>::Zero();
    G(0, 0) = G(1, 1) = 0.5f * dt * dt;
    G(2, 0) = G(3, 1) = dt;
    P = F * P * F.transpose() + a2 * G * G.transpose();
  }

  const BallPercept& percept = *ballPercept;
  if(percept.seen)
  {
    const float sigma = p.measurementDeviation + p.measurementDeviationPerMetre * percept.position.norm();
    const float variance = sigma * sigma;
    if(!started)
      start(percept.position, variance);
    else
    {
      const Eigen::Vector2f innovation = percept.position - x.head<2>();
      const Eigen::Matrix2f S = P.topLeftCorner<2, 2>() + variance * Eigen::Matrix2f::Identity();
      const Eigen::Matrix2f inverse = S.inverse();
      if(innovation.dot(inverse * innovation) > p.gate)
        start(percept.position, variance);
      else
      {
        const Eigen::Matrix<float, 4, 2> K = P.leftCols<2>() * inverse;
        x += K * innovation;
        P = (Eigen::Matrix4f::Identity() - K * Eigen::Matrix<float, 2, 4>::Identity()) * P;
        P = 0.5f * (P + P.transpose()).eval();
      }
    }
    if(x.tail<2>().norm() > p.maxSpeed)
      x.tail<2>() *= p.maxSpeed / x.tail<2>().norm();
    ballModel->lastSeen = time;
  }

  ballModel->position = x.head<2>();
  ballModel->velocity = x.tail<2>();
  ballModel->isValid = started && ballModel->lastSeen >= 0.0 && time - ballModel->lastSeen <= p.validFor;
}

MAKE_MODULE(BallLocator)
} // namespace tessera
