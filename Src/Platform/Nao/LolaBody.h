// The body side of the NAO V6 platform: a thread that answers every LoLA sensor message
// (83 Hz) with actuator values, and keeps the latest message for the cycle, which runs at
// the camera's 30 Hz. Without a motion engine it moves the head only: towards the last
// HeadMotionRequest at its speed, within the head's joint limits; the other joints hold
// the measured angle at `bodyStiffness` (0: limp, so start the robot sitting).
#pragma once

#include "Platform/Nao/LolaClient.h"

#include <atomic>
#include <mutex>
#include <string>
#include <thread>

namespace tessera
{
struct HeadTarget
{
  float yaw = 0.f;   // rad, positive left
  float pitch = 0.f; // rad, positive down
  float speed = 1.f; // rad/s
};

struct LolaBodySettings
{
  float headStiffness = 0.6f;
  float bodyStiffness = 0.f;
};

/** NAO head joint limits (rad), from SoftBank's joint documentation. */
constexpr float headYawLimit = 2.0857f;
constexpr float headPitchMin = -0.6720f; // up
constexpr float headPitchMax = 0.5149f;  // down

/**
 * One 12 ms step of the actuator values: `commanded` (the head angles sent last, or the
 * measured ones before the first step) moves towards `target` by at most speed * dt on
 * each joint; LEDs: the ears show the battery charge, the chest is blue while running.
 */
LolaActuators lolaActuators(const LolaSensors& sensors, const HeadTarget& target, float dt,
                            const LolaBodySettings& settings, float& commandedYaw, float& commandedPitch);

class LolaBody
{
public:
  struct Reading
  {
    LolaSensors sensors;
    double time = 0.0; // when it arrived: seconds of the steady clock (CLOCK_MONOTONIC on Linux)
    std::int64_t messages = 0;
  };

  /** Connects, waits for the first sensor message (so that a silent LoLA fails here), starts the
   * thread. */
  LolaBody(const std::string& socketPath, const LolaBodySettings& settings);
  ~LolaBody();
  LolaBody(const LolaBody&) = delete;
  LolaBody& operator=(const LolaBody&) = delete;

  /** The latest sensor message. If the thread has stopped on an error, throws it (a LolaError). */
  Reading latest() const;
  void setHeadTarget(const HeadTarget& target);

private:
  void run();

  LolaClient client;
  LolaBodySettings settings;
  mutable std::mutex mutex; // guards reading, target, error
  Reading reading;
  HeadTarget target;
  std::string error;
  std::atomic<bool> stopping{false};
  std::thread thread;
};
} // namespace tessera
