// The SelfLocator's estimate from its particles (ParticleClusters): the last estimate's
// cluster stays until another has outweighed it by keepClusterRatio for confirmTime without a
// break. Two clusters of point masses, their weights chosen by hand: 0.3 at the last
// estimate against 0.7 elsewhere outweighs it (0.3 * 1.5 = 0.45 < 0.7), 0.5 against 0.5 does not.
#include "Modules/Modeling/SelfLocator/ParticleClusters.h"

#include <gtest/gtest.h>

using namespace tessera;

namespace
{
const Pose2f here(0.f, -1.f, 0.f), there(0.f, 2.f, 1.f);

/** Ten particles at `here` sharing `hereMass`, ten at `there` sharing the rest. */
std::vector<Particle> twoClusters(float hereMass)
{
  std::vector<Particle> samples;
  for(int i = 0; i < 10; ++i)
    samples.push_back({here, hereMass / 10.f});
  for(int i = 0; i < 10; ++i)
    samples.push_back({there, (1.f - hereMass) / 10.f});
  return samples;
}

bool at(const PoseEstimate& estimate, const Pose2f& pose)
{
  return (estimate.mean.translation - pose.translation).norm() < 1e-4f;
}
} // namespace

TEST(ParticleClusters, AnotherClusterTakesOverOnlyOnceItHasOutweighedTheEstimatesForConfirmTime)
{
  ClusterParameters parameters;
  parameters.keepClusterRatio = 1.5f;
  parameters.confirmTime = 0.3f;
  ParticleClusters clusters(parameters);
  std::vector<Particle> outweighed = twoClusters(0.3f);
  // 0.0, 0.1, 0.2 s: outweighed for less than 0.3 s, the estimate stays.
  for(double time : {0.0, 0.1, 0.2})
    EXPECT_TRUE(at(clusters.estimate(outweighed, here, time), here)) << time << " s";
  EXPECT_TRUE(at(clusters.estimate(outweighed, here, 0.3), there));
}

TEST(ParticleClusters, ABreakInBeingOutweighedStartsTheConfirmTimeAgain)
{
  ParticleClusters clusters(ClusterParameters{0.5f, 0.5f, 1.5f, 0.3f});
  std::vector<Particle> outweighed = twoClusters(0.3f), even = twoClusters(0.5f);
  EXPECT_TRUE(at(clusters.estimate(outweighed, here, 0.0), here));
  EXPECT_TRUE(at(clusters.estimate(outweighed, here, 0.2), here));
  EXPECT_TRUE(at(clusters.estimate(even, here, 0.25), here)); // the break
  EXPECT_TRUE(at(clusters.estimate(outweighed, here, 0.3), here));
  EXPECT_TRUE(at(clusters.estimate(outweighed, here, 0.5), here));
  EXPECT_TRUE(at(clusters.estimate(outweighed, here, 0.6), there)); // 0.3 s after 0.3 s
}

TEST(ParticleClusters, WithoutConfirmTimeOrALastEstimateTheHeaviestClusterWinsAtOnce)
{
  ParticleClusters atOnce(ClusterParameters{0.5f, 0.5f, 1.5f, 0.f});
  std::vector<Particle> outweighed = twoClusters(0.3f);
  EXPECT_TRUE(at(atOnce.estimate(outweighed, here, 0.0), there));
  ParticleClusters clusters(ClusterParameters{0.5f, 0.5f, 1.5f, 0.3f});
  EXPECT_TRUE(at(clusters.estimate(outweighed, std::nullopt, 0.0), there));
}
