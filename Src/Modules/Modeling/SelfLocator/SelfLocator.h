// Provides RobotPose and SideConfidence by Monte Carlo localization (a particle filter,
// Bader et al. 2012, Sec. 2) from OdometryData, this frame's GoalPercept and LinePercept,
// and the background compass's OrientationPDF (Sec. 4.3 and 5: each particle's weight is
// multiplied by the density around its orientation).
//
// Each frame:
// Predict: every particle moves by the odometry offset since the last frame, with noise.
// Weigh: by the percepts (PerceptModel: posts, line points, the centre circle, all of them
//   point-symmetric) and, while it is usable, by the compass (CompassModel).
// Estimate: the mean of the heaviest cluster of particles (ParticleClusters).
// Side: the belief in the playing direction (SideBelief) follows the estimate, the
//   compass and the teammates (TeamSideEvidence, last cycle's); once it says the estimate is
//   the mirror image of the truth, the particles are mirrored (the percepts cannot tell, so
//   they explain both alike). SideConfidence is the belief, capped by the particle mass
//   near the estimate against the mass near its mirror image.
// Resample: augmented MCL keeps long- and short-term averages of how well the particles
//   explain the percepts; when the short one drops below the long one (the robot was
//   moved), some particles are replaced by poses drawn from the percepts (SensorResetting),
//   each on the estimate's side while the side is decided (or the compass unused), else on
//   the side the compass favours. Otherwise the particles are resampled when their weights
//   have become uneven.
// Start: on the own half's side lines (where the rules put robots in INITIAL), around a
//   configured pose, anywhere on the own half, or anywhere; placed there again on entering
//   INITIAL and on return from a penalty (GameState, written by the platform).
#pragma once

#include "Framework/Module.h"
#include "Modules/Modeling/SelfLocator/CompassModel.h"
#include "Modules/Modeling/SelfLocator/Particle.h"
#include "Modules/Modeling/SelfLocator/ParticleClusters.h"
#include "Modules/Modeling/SelfLocator/PerceptModel.h"
#include "Modules/Modeling/SelfLocator/SensorResetting.h"
#include "Modules/Modeling/SelfLocator/SideBelief.h"
#include "Representations/Configuration/FieldDimensions.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Infrastructure/GameState.h"
#include "Representations/Modeling/OrientationPDF.h"
#include "Representations/Modeling/RobotPose.h"
#include "Representations/Modeling/SideConfidence.h"
#include "Representations/Modeling/TeamSideEvidence.h"
#include "Representations/MotionControl/OdometryData.h"
#include "Representations/Perception/GoalPercept.h"
#include "Representations/Perception/LinePercept.h"

#include <optional>
#include <random>
#include <vector>

namespace tessera
{
enum class InitialPlacement
{
  sidelines, // on the own half's side lines, facing the field (INITIAL)
  startPose, // around `startPose`
  ownHalf,   // anywhere on the own half, any orientation
  uniform    // anywhere on the carpet, any orientation
};
TESSERA_ENUM(InitialPlacement, {InitialPlacement::sidelines, "sidelines"}, {InitialPlacement::startPose, "startPose"},
             {InitialPlacement::ownHalf, "ownHalf"}, {InitialPlacement::uniform, "uniform"})

struct ParticleFilterParameters
{
  int particles = 200;
  int seed = 1;

  // Start.
  InitialPlacement initialPlacement = InitialPlacement::sidelines;
  Pose2f startPose{pi / 2.f, -1.5f, -2.f}; // only for startPose (field frame)
  float startDeviation = 0.1f;             // m, of the position around a known placement
  float startRotationDeviation = 0.1f;     // rad
  bool resetOnGameState = true;            // place again on entering INITIAL / return from penalty

  // Motion model: noise of the odometry offset per frame.
  float translationNoise = 0.1f;       // relative to the distance walked
  float rotationNoise = 0.1f;          // relative to the rotation
  float rotationPerMetre = 0.1f;       // rad of rotation error per metre walked
  float translationDiffusion = 0.004f; // m every frame, keeps the particles from collapsing
  float rotationDiffusion = 0.004f;    // rad every frame

  // Augmented MCL with sensor resetting.
  float alphaSlow = 0.01f; // rate of the long-term average of the percepts' likelihood
  float alphaFast = 0.2f;  // rate of the short-term average
  float resetRatio = 0.9f; // short below this times long: start resetting
  // per percept, at the right pose: where the long-term average starts
  float expectedLikelihood = 0.8f;
  float maxResetFraction = 0.2f; // of the particles replaced in one frame

  // Resampling and validity.
  // effective sample size below this fraction of particles: resample
  float resampleThreshold = 0.6f;
  float validityRate = 0.1f; // per frame with percepts, of the validity's running average
  float minValidity = 0.5f;  // after a uniform start, RobotPose is valid from this on

  /** 1..maxParticles particles, noises >= 0, rates and fractions in [0, 1]. */
  void validate() const;

  // Time and memory grow with the particles: 100000 take about a second a frame, far more
  // than a robot can spend, and more would only run out of memory.
  static constexpr int maxParticles = 100000;
};
TESSERA_SERIALIZE(ParticleFilterParameters, particles, seed, initialPlacement, startPose, startDeviation,
                  startRotationDeviation, resetOnGameState, translationNoise, rotationNoise, rotationPerMetre,
                  translationDiffusion, rotationDiffusion, alphaSlow, alphaFast, resetRatio, expectedLikelihood,
                  maxResetFraction, resampleThreshold, validityRate, minValidity)

/** The parameters by the part that uses them. */
struct SelfLocatorParameters
{
  ParticleFilterParameters filter;
  PerceptModelParameters percepts;
  CompassParameters compass;
  SideBeliefParameters side;
  ClusterParameters clusters;

  /** Each group's checks (the keys are flat: no group's key is in another). */
  void validate() const;
};
// selfLocator.json is one flat object: the groups' keys side by side (no key is in two groups).
void to_json(nlohmann::json& json, const SelfLocatorParameters& parameters);
void from_json(const nlohmann::json& json, SelfLocatorParameters& parameters);

class SelfLocator : public Module
{
  Requires<OdometryData> odometryData{this};
  Requires<FrameInfo> frameInfo{this};
  Requires<FieldDimensions> fieldDimensions{this};
  Requires<GoalPercept> goalPercept{this};
  Requires<LinePercept> linePercept{this};
  Requires<OrientationPDF> orientationPDF{this};
  Uses<GameState> gameState{this};
  Uses<TeamSideEvidence> teamSideEvidence{this};
  Provides<RobotPose> robotPose{this};
  Provides<SideConfidence> sideConfidence{this};
  Parameters<SelfLocatorParameters> parameters{this};

public:
  void initialize() override;
  void update() override;

  const std::vector<Particle>& particles() const { return samples; }

private:
  void place(InitialPlacement placement);
  void placeOnSidelines(float minX, float maxX);
  void followGameState();

  void predict();
  /** Multiplies the weights by the percepts' likelihood; returns how many percepts were used. */
  float weigh(const Observations& observations, bool compass);
  /** Writes RobotPose from the particles; returns the estimate. */
  Pose2f estimate();
  /** The playing direction, after the estimate moved from `previous` to `mean`. */
  void believeSide(const std::optional<Pose2f>& previous, Pose2f mean, bool compass);
  /** RobotPose's validity: a running average of how well the estimate explains the percepts. */
  void judgeValidity(const Observations& observations, float percepts);
  /** How many particles sensor resetting replaces this frame. */
  int replacements(float percepts);
  /** Whether the effective sample size has fallen below resampleThreshold. */
  bool weightsUneven() const;
  void resample(int replaced, const Observations& observations, bool compass);

  /** The pose or its mirror image, whichever the compass or the current estimate favours. */
  Pose2f preferSide(const Pose2f& pose, bool compass);

  /** The last estimate, if it is known (see estimateKnown). */
  std::optional<Pose2f> knownEstimate() const;
  const FieldModel& field() const { return perceptModel->field(); }

  std::mt19937 random;
  std::optional<PerceptModel> perceptModel; // for the field of fieldFor
  FieldDimensions fieldFor;
  CompassModel compassModel;
  ParticleClusters clusters;
  SideBelief side;
  std::vector<Particle> samples;
  std::vector<Particle> scratch;

  bool placed = false;
  std::optional<Pose2f> lastOdometry;
  std::optional<GamePhase> lastPhase;
  bool played = false; // PLAYING since the last INITIAL (or the start)
  bool lastPenalized = false;
  float slowAverage = 0.f, fastAverage = 0.f; // of the per-percept likelihood
  bool averagesStarted = false;
  std::optional<Pose2f> lastEstimate;
  // the start was a known placement, or the validity reached minValidity
  bool estimateKnown = false;
  float validity = 0.f;
};
} // namespace tessera
