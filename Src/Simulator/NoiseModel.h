// How a simulated NAO is imperfect in the ways a real one is (the `noise` section of
// Scenes/*.json): its torso rocks with the step rhythm while it walks, its inertial unit
// reports that with a bias, noise and a lag, its head joint sensors are noisy, its cameras
// sit slightly off the nominal mounting (an error its CameraCalibration does not know), and
// its images carry sensor noise. Angles in radians, times in seconds, image noise in 8-bit
// levels. `enabled: false` switches all of it off: the simulated robot is then the nominal one.
// Each robot draws its own errors from a generator of its own, seeded by the scene's seed,
// its team and its number, so a robot keeps them whoever else plays.
#pragma once

#include "Framework/Representation.h"

#include <cstdint>
#include <random>

namespace tessera
{
/**
 * The torso's rock while walking: the body swings over the support foot once per step pair
 * (roll, period two steps) and dips forward once per step (pitch), each step with its own
 * amplitude within +-variation of the nominal; it fades in and out over one step.
 */
struct SwayModel
{
  float stepDuration = 0.25f; // s a step (B-Human's walk: baseWalkPeriod 250 ms)
  float roll = 0.035f;        // rad amplitude (2 deg)
  float pitch = 0.017f;       // rad amplitude (1 deg)
  float variation = 0.2f;     // each step's amplitudes: nominal times uniform [1 - variation, 1 + variation]
};
TESSERA_SERIALIZE(SwayModel, stepDuration, roll, pitch, variation)

/** What the inertial unit's torso angles (roll and pitch) get wrong. */
struct InertialNoise
{
  float bias = 0.006f;  // rad, each robot's constant offset per axis, uniform in +-bias
  float noise = 0.003f; // rad, std dev of each reading (white)
  float lag = 0.02f;    // s the readings trail the torso (whole simulation steps)
};
TESSERA_SERIALIZE(InertialNoise, bias, noise, lag)

/** Each of a robot's cameras is turned off the nominal mount by its own uniform angles within these. */
struct CameraMountError
{
  float tilt = 0.014f; // rad (0.8 deg)
  float roll = 0.014f; // rad
  float pan = 0.009f;  // rad (0.5 deg)
};
TESSERA_SERIALIZE(CameraMountError, tilt, roll, pan)

/** Gaussian noise per pixel of the YUV422 image. */
struct ImageNoiseLevels
{
  float luma = 3.f;   // std dev of Y, 8-bit levels
  float chroma = 2.f; // std dev of U and V
};
TESSERA_SERIALIZE(ImageNoiseLevels, luma, chroma)

struct NoiseModel
{
  bool enabled = true;
  SwayModel sway;
  InertialNoise inertial;
  float headJoints = 0.002f; // rad, std dev of each head yaw and pitch reading
  CameraMountError cameraMount;
  ImageNoiseLevels image;

  /** Checks ranges (see Validation.h). */
  void validate() const;
};
TESSERA_SERIALIZE(NoiseModel, enabled, sway, inertial, headJoints, cameraMount, image)

/** What a robot's own generator is for: each source has a stream of its own. */
enum class NoiseSource : std::uint32_t
{
  sway = 1,
  inertial,
  headJoints,
  cameraMount,
  image
};

/** The generator of one robot's noise of one source, for the scene's seed. */
std::mt19937 robotRandom(std::uint32_t seed, int team, int number, NoiseSource source);
} // namespace tessera
