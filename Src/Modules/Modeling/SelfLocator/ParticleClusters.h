// The SelfLocator's pose estimate from its particles: the mean of the heaviest cluster.
// A symmetric field keeps two clusters of about equal weight, the pose and its mirror
// image, so the last estimate's cluster stays unless another is clearly heavier: the
// estimate must not jump between them from frame to frame.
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

  /** A radius and an angle > 0, a ratio >= 1. */
  void validate() const;
};
TESSERA_SERIALIZE(ClusterParameters, clusterRadius, clusterAngle, keepClusterRatio)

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

  /** The mean of the heaviest cluster, or of `lastEstimate`'s; sets every particle's heading. */
  PoseEstimate estimate(std::vector<Particle>& samples, const std::optional<Pose2f>& lastEstimate) const;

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
};
} // namespace tessera
