// The SelfLocator's pose estimate from its particles: the mean of the heaviest cluster.
// A symmetric field keeps two clusters of about equal weight, the pose and its mirror
// image, so the last estimate's cluster stays unless another is clearly heavier, and has
// been for confirmFrames frames in a row: the estimate must not jump between them from
// frame to frame. (Without the wait, one frame of odd percepts let freshly reset particles
// outweigh the robot's cluster: the estimate jumped metres away and back within 0.03-0.3 s,
// dozens of times a match on Hall2024, each jump costing the side belief; see SideBelief.)
#pragma once

#include "Framework/Representation.h"
#include "Libs/Math/Pose2f.h"
#include "Modules/Modeling/SelfLocator/Particle.h"

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace tessera
{
struct ClusterParameters
{
  float clusterRadius = 0.5f;    // m: particles this close (and clusterAngle) form a cluster
  float clusterAngle = 0.5f;     // rad
  float keepClusterRatio = 1.5f; // 1: the last estimate's cluster stays unless another is this much heavier
  int confirmFrames = 10;        // for this many frames in a row (1: at once)

  /** A radius and an angle > 0, a ratio >= 1, confirmFrames >= 1. */
  void validate() const;
};
TESSERA_SERIALIZE(ClusterParameters, clusterRadius, clusterAngle, keepClusterRatio, confirmFrames)

/** The mean pose of a cluster and the covariance of (x, y, rotation) in it. */
struct PoseEstimate
{
  Pose2f mean;
  Eigen::Matrix3f covariance = Eigen::Matrix3f::Identity();
};

class ParticleClusters
{
public:
  explicit ParticleClusters(const ClusterParameters& parameters = {});

  /**
   * The mean of `lastEstimate`'s cluster, or of the heaviest once that has outweighed it for
   * confirmFrames calls in a row (at once without a last estimate); sets every particle's heading.
   */
  PoseEstimate estimate(std::vector<Particle>& samples, const std::optional<Pose2f>& lastEstimate);

  /** Weight of the particles within the cluster radius and angle of `centre` (headings set by estimate()). */
  float massNear(const std::vector<Particle>& samples, const Pose2f& centre) const;

  /** How far (m + rad) a new estimate must lie from the last one to have jumped: the cluster's extent. */
  float jump() const { return parameters.clusterRadius + parameters.clusterAngle; }

private:
  bool near(const Particle& particle, const Pose2f& centre, const Eigen::Vector2f& heading) const;
  float massNear(const std::vector<Particle>& samples, const Pose2f& centre, const Eigen::Vector2f& heading) const;
  Pose2f meanNear(const std::vector<Particle>& samples, const Pose2f& centre, Eigen::Matrix3f* covariance) const;

  ClusterParameters parameters;
  float radiusSquared, cosine; // of the cluster's radius and angle
  int outweighed = 0;          // calls in a row in which another cluster outweighed the last estimate's
};
} // namespace tessera
