// Provides GoalPercept, LinePercept and BallPercept from the simulator's ground truth
// (GroundTruthRobotPose, GroundTruthBall) and FieldDimensions: what a perfect perceptor
// would report, degraded by configurable noise and misses. It exists to test and measure
// the SelfLocator and BallLocator apart from image processing; the image-based
// perceptors are the default.
//
// "In view" means in the image: a post's foot point, a line point or the ball's centre
// must project, with the CameraMatrix and CameraInfo, inside the image and in front of
// the camera, and lie within the range a perceptor would still report. Everything
// random comes from the module's own generator, seeded by a parameter: same inputs and
// seed, same percepts.
#pragma once

#include "Framework/Module.h"
#include "Representations/Configuration/FieldDimensions.h"
#include "Representations/Infrastructure/CameraInfo.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Infrastructure/GroundTruthBall.h"
#include "Representations/Infrastructure/GroundTruthRobotPose.h"
#include "Representations/Perception/BallPercept.h"
#include "Representations/Perception/CameraMatrix.h"
#include "Representations/Perception/GoalPercept.h"
#include "Representations/Perception/LinePercept.h"
#include "Tools/Field/FieldModel.h"

#include <memory>
#include <optional>
#include <random>

namespace tessera
{
struct OraclePerceptProviderParameters
{
  int seed = 1;

  // Goal posts: bearing and distance of the foot point, each with Gaussian noise.
  float postBearingDeviation = 0.02f;  // rad
  float postDistanceDeviation = 0.05f; // relative to the distance
  float postMissRate = 0.1f;           // chance that a post in view is not reported
  float maxPostDistance = 6.f;         // m
  // left/right known when the crossbar next to the post is in the image
  bool sideFromCrossbar = true;
  float falsePostRate = 0.f; // chance per frame of one post where there is none (in view, random)

  // Field lines: points every linePointSpacing along the markings, noisy in the robot frame.
  float linePointSpacing = 0.1f;       // m, on the field
  float lineDeviation = 0.02f;         // m at the robot
  float lineDeviationPerMetre = 0.02f; // m more per metre of distance
  float lineMissRate = 0.2f;
  float maxLineDistance = 3.f; // m
  int maxLinePoints = 60;      // a random subset when more are in view
  int minCirclePoints = 6;     // circle samples in view before the centre circle is recognized
  float circleMissRate = 0.2f;
  float circleDeviation = 0.05f; // m, of its centre, plus lineDeviationPerMetre per metre

  // Ball: the centre's ground point, noisy in the robot frame.
  float ballDeviation = 0.02f; // m at the robot
  float ballDeviationPerMetre = 0.03f;
  float ballMissRate = 0.1f;
  float maxBallDistance = 5.f;

  /** Deviations and distances >= 0, rates in [0, 1], a line point spacing > 0. */
  void validate() const;
};
TESSERA_SERIALIZE(OraclePerceptProviderParameters, seed, postBearingDeviation, postDistanceDeviation, postMissRate,
                  maxPostDistance, sideFromCrossbar, falsePostRate, linePointSpacing, lineDeviation,
                  lineDeviationPerMetre, lineMissRate, maxLineDistance, maxLinePoints, minCirclePoints, circleMissRate,
                  circleDeviation, ballDeviation, ballDeviationPerMetre, ballMissRate, maxBallDistance)

class OraclePerceptProvider : public Module
{
  Requires<GroundTruthRobotPose> groundTruthRobotPose{this};
  Requires<GroundTruthBall> groundTruthBall{this};
  Requires<FieldDimensions> fieldDimensions{this};
  Requires<CameraMatrix> cameraMatrix{this};
  Requires<CameraInfo> cameraInfo{this};
  Requires<FrameInfo> frameInfo{this};
  Provides<GoalPercept> goalPercept{this};
  Provides<LinePercept> linePercept{this};
  Provides<BallPercept> ballPercept{this};
  Parameters<OraclePerceptProviderParameters> parameters{this};

public:
  void initialize() override;
  void update() override;

private:
  void perceivePosts(const Pose2f& pose);
  void perceiveLines(const Pose2f& pose);
  void perceiveBall();
  /** The pixel of a robot-frame point if it lies inside the image, in front of the camera. */
  std::optional<Eigen::Vector2f> inImage(const Eigen::Vector3f& pointInRobot) const;
  bool missed(float rate);
  float gaussian(float sigma);

  std::mt19937 random;
  std::unique_ptr<FieldModel> field; // rebuilt whenever FieldDimensions change
  FieldDimensions fieldFor;
  std::vector<FieldModel::Sample> lineSamples;
};
} // namespace tessera
