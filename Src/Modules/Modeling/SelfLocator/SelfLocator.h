// Provides RobotPose and SideConfidence by Monte Carlo localization (a particle filter,
// Bader et al. 2012, Sec. 2) from OdometryData, this frame's GoalPercept and LinePercept,
// and the background compass's OrientationPDF (Sec. 4.3 and 5: each particle's weight is
// multiplied by the density around its orientation).
//
// Motion: every particle moves by the odometry offset since the last frame, with noise.
// Sensors: goal posts by bearing and distance (both goals look alike, so a post is
//   explained by the best-fitting of the four, or of the two of its side when the
//   crossbar showed it), line points against a precomputed distance map of the markings,
//   the centre circle. All of them are point-symmetric: a particle and its mirror image
//   through the field centre score alike, only the compass tells them apart.
// Compass: used while the OrientationPDF is valid, informative and peaked near the
//   estimate's orientation or its mirror image's, and `useOrientationPDF` is on (off: the
//   NoCompass baseline). It weights the particles, and it feeds the belief in the playing
//   direction; once that belief says the estimate is the mirror image of the truth, the
//   particles are mirrored (the percepts cannot tell, so they explain both alike).
// Augmented MCL: long- and short-term averages of how well the particles explain the
//   percepts; when the short one drops below the long one (the robot was moved), some
//   particles are replaced by poses drawn from the percepts (sensor resetting): two posts
//   of one goal give two poses, mirror images of each other; one post or the centre
//   circle a circle of poses.
// Start: on the own half's side lines (where the rules put robots in INITIAL), around a
//   configured pose, anywhere on the own half, or anywhere; placed there again on entering
//   INITIAL and on return from a penalty (GameState, written by the platform).
// Estimate: the mean of the heaviest cluster of particles. SideConfidence: a belief in
//   the playing direction fed by the start (the rules place robots on their own half) and
//   the compass's odds of the mirrored orientation (each frame's clamped: the compass errs
//   in runs), turned over when the estimate jumps to its mirror image, lost when it jumps
//   elsewhere, fading with sensor resets while undecided; capped by the particle mass near
//   the estimate against the mass near its mirror image.
#pragma once

#include "Framework/Module.h"
#include "Representations/Configuration/FieldDimensions.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Infrastructure/GameState.h"
#include "Representations/Modeling/OrientationPDF.h"
#include "Representations/Modeling/RobotPose.h"
#include "Representations/Modeling/SideConfidence.h"
#include "Representations/MotionControl/OdometryData.h"
#include "Representations/Perception/GoalPercept.h"
#include "Representations/Perception/LinePercept.h"
#include "Tools/Field/FieldModel.h"
#include "Tools/Field/LineDistanceMap.h"

#include <array>
#include <memory>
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

struct SelfLocatorParameters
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

  // Sensor models (Gaussian errors; each percept may be an outlier with this probability).
  float outlierProbability = 0.1f;
  float postBearingDeviation = 0.05f;    // rad
  float postDistanceDeviation = 0.15f;   // relative to the distance
  float postMinDistanceDeviation = 0.1f; // m
  float lineDeviation = 0.05f;           // m at the robot
  float lineDeviationPerMetre = 0.05f;   // m more per metre of distance
  int maxLinePoints = 40;                // an even subset of the percept's points
  // the line points of a frame count as at most this many independent ones
  float effectiveLinePoints = 10.f;
  float circleDeviation = 0.15f; // m, of the centre, plus lineDeviationPerMetre per metre

  // Compass (OrientationPDF).
  bool useOrientationPDF = true;
  float minInformativeness = 0.05f; // a flatter density is ignored
  float orientationFloor = 0.1f;    // the density is mixed with this much of a flat one
  // rad either side of a particle's orientation over which the density is summed for its
  // weight: pi/2 weighs only the side (the lines give the orientation more precisely), 0 the
  // density at the orientation itself
  float orientationWindow = 1.5707964f;
  // rad: a density peaked further from the estimate and its mirror image is ignored
  float maxCompassDeviation = 0.25f;
  float sideWindow = 1.5707964f;     // rad either side of the estimate's orientation that counts as it
  float compassSideGain = 0.1f;      // of the compass's log-odds of the side added each frame
  // the most a single frame's compass is believed about the side (its log-odds are clamped)
  float compassReliability = 0.85f;
  float flipBelow = 0.1f;            // side confidence below which the particles are mirrored
  float knownSideConfidence = 0.99f; // after a placement on the own half
  float maxSideConfidence = 0.999f;  // the belief in the side saturates here, so it can turn quickly

  // Augmented MCL with sensor resetting.
  float alphaSlow = 0.01f; // rate of the long-term average of the percepts' likelihood
  float alphaFast = 0.2f;  // rate of the short-term average
  float resetRatio = 0.9f; // short below this times long: start resetting
  // per percept, at the right pose: where the long-term average starts
  float expectedLikelihood = 0.8f;
  float maxResetFraction = 0.2f;   // of the particles replaced in one frame
  float goalWidthTolerance = 0.3f; // m: two posts this close to the goal's width apart are one goal

  // Resampling and estimate.
  // effective sample size below this fraction of particles: resample
  float resampleThreshold = 0.6f;
  float clusterRadius = 0.5f; // m: particles this close (and clusterAngle) form a cluster
  float clusterAngle = 0.5f;  // rad
  // the last estimate's cluster stays unless another is this much heavier
  float keepClusterRatio = 1.5f;
  float validityRate = 0.1f; // per frame with percepts, of the validity's running average
  float minValidity = 0.5f;  // after a uniform start, RobotPose is valid from this on

  /** At least one particle, a compass reliability in (0.5, 1). */
  void validate() const;
};
TESSERA_SERIALIZE(SelfLocatorParameters, particles, seed, initialPlacement, startPose, startDeviation,
                  startRotationDeviation, resetOnGameState, translationNoise, rotationNoise, rotationPerMetre,
                  translationDiffusion, rotationDiffusion, outlierProbability, postBearingDeviation,
                  postDistanceDeviation, postMinDistanceDeviation, lineDeviation, lineDeviationPerMetre, maxLinePoints,
                  effectiveLinePoints, circleDeviation, useOrientationPDF, minInformativeness, orientationFloor,
                  orientationWindow, maxCompassDeviation, sideWindow, compassSideGain, compassReliability, flipBelow,
                  knownSideConfidence, maxSideConfidence, alphaSlow, alphaFast, resetRatio, expectedLikelihood,
                  maxResetFraction, goalWidthTolerance, resampleThreshold, clusterRadius, clusterAngle,
                  keepClusterRatio, validityRate, minValidity)

/**
 * The pose that sees the posts of one goal at `left` and `right` (robot frame; left as
 * seen from the field, so at the larger bearing) if they are the opponent goal's; the
 * second pose is its mirror image, which sees the own goal the same way.
 */
std::array<Pose2f, 2> posesFromGoal(const Eigen::Vector2f& left, const Eigen::Vector2f& right, const FieldModel& field);

/**
 * The pose that sees a post standing at `post` (field frame) at `bearing` and `distance`,
 * when the direction from the robot to the post is `direction` (field frame).
 */
Pose2f poseSeeingPost(const Eigen::Vector2f& post, float bearing, float distance, float direction);

struct Particle
{
  Pose2f pose;
  float weight = 1.f;
  // (cos, sin) of the rotation, while estimating
  Eigen::Vector2f heading = Eigen::Vector2f::UnitX();
};

class SelfLocator : public Module
{
  Requires<OdometryData> odometryData{this};
  Requires<FrameInfo> frameInfo{this};
  Requires<FieldDimensions> fieldDimensions{this};
  Requires<GoalPercept> goalPercept{this};
  Requires<LinePercept> linePercept{this};
  Requires<OrientationPDF> orientationPDF{this};
  Uses<GameState> gameState{this};
  Provides<RobotPose> robotPose{this};
  Provides<SideConfidence> sideConfidence{this};
  Parameters<SelfLocatorParameters> parameters{this};

public:
  void initialize() override;
  void update() override;

  const std::vector<Particle>& particles() const { return samples; }

private:
  struct Observations; // this frame's percepts, prepared for the sensor models

  void place(InitialPlacement placement);
  void placeOnSidelines(float minX, float maxX);
  void followGameState();
  void moveByOdometry();
  Observations observe() const;
  /** Multiplies the weights by the percepts' likelihood; returns how many percepts were used. */
  float weighByPercepts(const Observations& observations, bool compass);
  /** 0..1: how well a pose explains the percepts, without outliers. */
  float fit(const Pose2f& pose, const Observations& observations) const;
  void estimate(bool compass);
  void resample(int replaced, const Observations& observations, bool compass);
  Pose2f drawFromPercepts(const Observations& observations, bool compass);
  Pose2f drawAnywhere(bool compass);
  /** Whether the belief in the playing direction is as sure as a placement by the rules makes it, either way. */
  bool sideDecided() const;
  /** The pose or its mirror image, whichever the compass or the current estimate favours. */
  Pose2f preferSide(const Pose2f& pose, bool compass);
  float drawOrientation(bool compass);
  bool near(const Particle& particle, const Pose2f& centre, const Eigen::Vector2f& heading) const;
  /** Weight of the particles within the cluster radius and angle of `centre`. */
  float massNear(const Pose2f& centre) const;
  float massNear(const Pose2f& centre, const Eigen::Vector2f& heading) const;
  Pose2f meanNear(const Pose2f& centre, Eigen::Matrix3f* covariance) const;
  bool compassUsable() const;
  /** This frame's compass weight for every orientation bin (compassTable). */
  void compassFactors();
  float compassFactor(float orientation) const;
  float gaussian(float sigma);
  float uniform(float from, float to);

  std::mt19937 random;
  std::unique_ptr<FieldModel> field;
  LineDistanceMap distanceMap;
  FieldDimensions fieldFor;
  std::vector<Particle> samples;
  std::vector<Particle> scratch;
  OrientationBins compassTable{};

  bool placed = false;
  std::optional<Pose2f> lastOdometry;
  std::optional<GamePhase> lastPhase;
  bool lastPenalized = false;
  float slowAverage = 0.f, fastAverage = 0.f; // of the per-percept likelihood
  bool averagesStarted = false;
  std::optional<Pose2f> lastEstimate;
  // the start was a known placement, or the validity reached minValidity
  bool estimateKnown = false;
  float sideOdds = 0.f; // log-odds that the estimate is not the mirror image of the truth
  float validity = 0.f;
  float clusterRadiusSquared = 0.f, clusterCosine = 1.f;
};
} // namespace tessera
