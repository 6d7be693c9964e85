// The SelfLocator's pose estimate from its particles: the mean of the heaviest cluster.
// A symmetric field keeps two clusters of about equal weight, the pose and its mirror
// image, so the last estimate's cluster stays unless another is clearly heavier, and has
// been without a break for confirmTime: the estimate must not jump between clusters from
// frame to frame. A single frame of odd percepts can let freshly drawn samples outweigh the
// robot's cluster for a frame or two; each such excursion would move the estimate metres
// away and back, and the side belief cannot follow an estimate that jumps (SideBelief).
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
  float confirmTime = 0.3f;      // s: ... for this long without a break (0: at once)

  /** A radius and an angle > 0, a ratio >= 1, a time >= 0. */
  void validate() const;
};
TESSERA_SERIALIZE(ClusterParameters, clusterRadius, clusterAngle, keepClusterRatio, confirmTime)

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
   * The mean of `lastEstimate`'s cluster, or of the heaviest once that has outweighed it
   * since confirmTime before `time` (s) without a break; at once without a last estimate.
   * Sets every particle's heading.
   */
  PoseEstimate estimate(std::vector<Particle>& samples, const std::optional<Pose2f>& lastEstimate, double time);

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
  std::optional<double> outweighedSince; // s: since when another cluster has outweighed the last estimate's
};
} // namespace tessera
