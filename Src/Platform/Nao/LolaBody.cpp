#include "Platform/Nao/LolaBody.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace tessera
{
namespace
{
double now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

float approach(float from, float to, float maxStep)
{
  return from + std::clamp(to - from, -maxStep, maxStep);
}
} // namespace

LolaActuators lolaActuators(const LolaSensors& sensors, const HeadTarget& target, float dt,
                            const LolaBodySettings& settings, float& commandedYaw, float& commandedPitch)
{
  LolaActuators actuators;
  actuators.position = sensors.position;
  actuators.stiffness.fill(settings.bodyStiffness);

  const float step = std::max(0.f, target.speed) * dt;
  commandedYaw = approach(commandedYaw, std::clamp(target.yaw, -headYawLimit, headYawLimit), step);
  commandedPitch = approach(commandedPitch, std::clamp(target.pitch, headPitchMin, headPitchMax), step);
  actuators.position[static_cast<std::size_t>(LolaJoint::headYaw)] = commandedYaw;
  actuators.position[static_cast<std::size_t>(LolaJoint::headPitch)] = commandedPitch;
  actuators.stiffness[static_cast<std::size_t>(LolaJoint::headYaw)] = settings.headStiffness;
  actuators.stiffness[static_cast<std::size_t>(LolaJoint::headPitch)] = settings.headStiffness;

  const float charge = std::clamp(sensors.battery[0], 0.f, 1.f);
  const int lit = static_cast<int>(std::lround(charge * 10.f));
  for(int i = 0; i < 10; ++i)
  {
    actuators.lEar[static_cast<std::size_t>(i)] = i < lit ? 1.f : 0.f;
    actuators.rEar[static_cast<std::size_t>(i)] = i < lit ? 1.f : 0.f;
  }
  actuators.chest = {0.f, 0.f, 1.f};
  return actuators;
}

LolaBody::LolaBody(const std::string& socketPath, const LolaBodySettings& settings)
    : client(socketPath), settings(settings)
{
  reading.sensors = client.receive();
  reading.time = now();
  reading.messages = 1;
  // Until the first HeadMotionRequest the head stays where it is.
  target = {reading.sensors[LolaJoint::headYaw], reading.sensors[LolaJoint::headPitch], 1.f};
  thread = std::thread([this] { run(); });
}

LolaBody::~LolaBody()
{
  stopping = true;
  client.shutdown();
  if(thread.joinable())
    thread.join();
}

LolaBody::Reading LolaBody::latest() const
{
  std::lock_guard<std::mutex> lock(mutex);
  if(!error.empty())
    throw LolaError(error);
  return reading;
}

void LolaBody::setHeadTarget(const HeadTarget& head)
{
  std::lock_guard<std::mutex> lock(mutex);
  target = head;
}

void LolaBody::run()
{
  // LoLA's period; a fixed step keeps the head's motion independent of scheduling jitter.
  constexpr float dt = 0.012f;
  LolaSensors sensors;
  {
    std::lock_guard<std::mutex> lock(mutex);
    sensors = reading.sensors;
  }
  // The first answer holds the head where it is; each later one follows the target as it
  // stood when its sensor message arrived.
  float commandedYaw = sensors[LolaJoint::headYaw], commandedPitch = sensors[LolaJoint::headPitch];
  HeadTarget head{commandedYaw, commandedPitch, 0.f};
  try
  {
    for(;;)
    {
      client.send(lolaActuators(sensors, head, dt, settings, commandedYaw, commandedPitch));
      sensors = client.receive();
      const double time = now();
      std::lock_guard<std::mutex> lock(mutex);
      reading.sensors = sensors;
      reading.time = time;
      ++reading.messages;
      head = target;
    }
  }
  catch(const std::exception& e)
  {
    std::lock_guard<std::mutex> lock(mutex);
    error = stopping ? "LoLA body stopped" : e.what();
  }
}
} // namespace tessera
