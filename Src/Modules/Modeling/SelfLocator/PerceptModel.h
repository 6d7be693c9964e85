// The SelfLocator's sensor models of the field's percepts (Bader et al. 2012, Sec. 2):
// goal posts by bearing and distance (both goals look alike, so a post is explained by
// the best-fitting of the four, or of the two of its side when the crossbar showed it),
// line points against a precomputed distance map of the markings, the centre circle.
// Gaussian errors; each percept may be an outlier. All of them are point-symmetric: a
// pose and its mirror image through the field centre score alike.
#pragma once

#include "Framework/Representation.h"
#include "Libs/Math/Pose2f.h"
#include "Representations/Configuration/FieldDimensions.h"
#include "Representations/Perception/GoalPercept.h"
#include "Representations/Perception/LinePercept.h"
#include "Tools/Field/FieldModel.h"
#include "Tools/Field/LineDistanceMap.h"

#include <Eigen/Core>
#include <array>
#include <optional>
#include <vector>

namespace tessera
{
struct PerceptModelParameters
{
  float outlierProbability = 0.1f;       // 0..1: that a percept is explained by no marking or post
  float postBearingDeviation = 0.05f;    // rad
  float postDistanceDeviation = 0.15f;   // relative to the distance
  float postMinDistanceDeviation = 0.1f; // m
  float lineDeviation = 0.05f;           // m at the robot
  float lineDeviationPerMetre = 0.05f;   // m more per metre of distance
  int maxLinePoints = 40;                // an even subset of the percept's points
  float effectiveLinePoints = 10.f;      // the line points of a frame count as at most this many independent ones
  float circleDeviation = 0.15f;         // m, of the centre, plus lineDeviationPerMetre per metre
  float goalWidthTolerance = 0.3f;       // m: two posts this close to the goal's width apart are one goal

  /** A probability in [0, 1), deviations > 0 (they divide), counts >= 1. */
  void validate() const;
};
TESSERA_SERIALIZE(PerceptModelParameters, outlierProbability, postBearingDeviation, postDistanceDeviation,
                  postMinDistanceDeviation, lineDeviation, lineDeviationPerMetre, maxLinePoints, effectiveLinePoints,
                  circleDeviation, goalWidthTolerance)

/** The percepts of one frame, with what the sensor models need precomputed. */
struct Observations
{
  struct Post
  {
    float bearing, distance;
    float bearingWeight, distanceWeight; // 1 / (2 sigma^2)
    PostSide side;
    Eigen::Vector2f position;
    Eigen::Vector2f direction; // unit vector at the bearing
  };
  struct Point
  {
    Eigen::Vector2f position;
    float weight; // 1 / (2 sigma^2)
  };
  std::vector<Post> posts;
  std::vector<Point> points;
  float lineExponent = 1.f; // tempers the line points to effectiveLinePoints
  bool circle = false;
  Eigen::Vector2f circleCentre = Eigen::Vector2f::Zero();
  float circleWeight = 0.f;
  std::optional<std::array<int, 2>> goal; // indices of a left and a right post of one goal

  /** How many independent percepts these are. */
  float count() const
  {
    return static_cast<float>(posts.size()) + lineExponent * static_cast<float>(points.size()) + (circle ? 1.f : 0.f);
  }
};

class PerceptModel
{
public:
  PerceptModel(const FieldDimensions& dimensions, const PerceptModelParameters& parameters);

  /** The field's markings and posts the models compare the percepts with. */
  const FieldModel& field() const { return field_; }

  /** This frame's percepts, prepared once for all poses. */
  Observations observe(const GoalPercept& goalPercept, const LinePercept& linePercept) const;

  /** The log-likelihood of the percepts at `pose`, outliers allowed for. */
  double logLikelihood(const Pose2f& pose, const Observations& observations) const;

  /** 0..1: how well `pose` explains the percepts, without outliers; -1 without percepts. */
  float fit(const Pose2f& pose, const Observations& observations) const;

private:
  PerceptModelParameters parameters;
  FieldModel field_;
  LineDistanceMap distanceMap;
};
} // namespace tessera
