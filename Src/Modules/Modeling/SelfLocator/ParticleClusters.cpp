#include "Modules/Modeling/SelfLocator/ParticleClusters.h"

#include "Framework/Validation.h"
#include "Libs/Math/Angle.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tessera
{
void ClusterParameters::validate() const
{
  checkPositive("clusterRadius", clusterRadius);
  checkPositive("clusterAngle", clusterAngle);
  checkRange("keepClusterRatio", keepClusterRatio, 1.0, std::numeric_limits<float>::max());
  checkNonNegative("confirmTime", confirmTime);
}

ParticleClusters::ParticleClusters(const ClusterParameters& parameters)
    : parameters(parameters), radiusSquared(parameters.clusterRadius * parameters.clusterRadius),
      cosine(std::cos(parameters.clusterAngle))
{
}

bool ParticleClusters::near(const Particle& particle, const Pose2f& centre, const Eigen::Vector2f& heading) const
{
  // Within the angle: the headings' dot product at least its cosine (no normalizing).
  return (particle.pose.translation - centre.translation).squaredNorm() <= radiusSquared &&
         particle.heading.dot(heading) >= cosine;
}

float ParticleClusters::massNear(const std::vector<Particle>& samples, const Pose2f& centre) const
{
  return massNear(samples, centre, {std::cos(centre.rotation), std::sin(centre.rotation)});
}

float ParticleClusters::massNear(const std::vector<Particle>& samples, const Pose2f& centre,
                                 const Eigen::Vector2f& heading) const
{
  float mass = 0.f;
  for(const Particle& particle : samples)
    if(near(particle, centre, heading))
      mass += particle.weight;
  return mass;
}

Pose2f ParticleClusters::meanNear(const std::vector<Particle>& samples, const Pose2f& centre,
                                  Eigen::Matrix3f* covariance) const
{
  const Eigen::Vector2f heading(std::cos(centre.rotation), std::sin(centre.rotation));
  float mass = 0.f;
  Eigen::Vector2f position = Eigen::Vector2f::Zero(), direction = Eigen::Vector2f::Zero();
  for(const Particle& particle : samples)
    if(near(particle, centre, heading))
    {
      mass += particle.weight;
      position += particle.weight * particle.pose.translation;
      direction += particle.weight * particle.heading;
    }
  if(!(mass > 0.f))
    return centre;
  const Pose2f mean(std::atan2(direction.y(), direction.x()), position / mass);
  if(covariance)
  {
    Eigen::Matrix3f sum = Eigen::Matrix3f::Zero();
    for(const Particle& particle : samples)
      if(near(particle, centre, heading))
      {
        const Eigen::Vector3f d(particle.pose.translation.x() - mean.translation.x(),
                                particle.pose.translation.y() - mean.translation.y(),
                                normalizeAngle(particle.pose.rotation - mean.rotation));
        sum += particle.weight * d * d.transpose();
      }
    *covariance = sum / mass;
  }
  return mean;
}

namespace
{
// s: far below a frame, above the rounding of a float time parameter and of summed frame times
constexpr double timeTolerance = 1e-4;
} // namespace

PoseEstimate ParticleClusters::estimate(std::vector<Particle>& samples, const std::optional<Pose2f>& lastEstimate,
                                        double time)
{
  for(Particle& particle : samples)
    particle.heading = {std::cos(particle.pose.rotation), std::sin(particle.pose.rotation)};
  // The heaviest cluster: the particle with the most weight around it, among every
  // k-th (after resampling, particles stand in groups of copies anyway).
  std::size_t best = 0;
  float bestMass = -1.f;
  const std::size_t stride = std::max<std::size_t>(1, samples.size() / 64);
  for(std::size_t i = 0; i < samples.size(); i += stride)
  {
    const float mass = massNear(samples, samples[i].pose, samples[i].heading);
    if(mass > bestMass)
    {
      bestMass = mass;
      best = i;
    }
  }
  Pose2f centre = samples[best].pose;
  if(!lastEstimate || massNear(samples, *lastEstimate) * parameters.keepClusterRatio >= bestMass)
    outweighedSince.reset();
  else if(!outweighedSince)
    outweighedSince = time;
  if(lastEstimate &&
     (!outweighedSince || time - *outweighedSince < static_cast<double>(parameters.confirmTime) - timeTolerance))
    centre = *lastEstimate;
  else
    outweighedSince.reset();
  centre = meanNear(samples, centre, nullptr);
  PoseEstimate estimate;
  estimate.mean = meanNear(samples, centre, &estimate.covariance);
  return estimate;
}
} // namespace tessera
