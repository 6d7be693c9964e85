#include "Framework/Cycle.h"
#include "TestModules.h"

#include <gtest/gtest.h>

using namespace tessera;

TEST(Isolation, TwoCyclesInOneProcessShareNothing)
{
  const ModulesConfig modules = {{"SensorData"}, {{"Estimate", "TestEstimator"}}};
  Config slow = Config::fromRoot(TESSERA_SOURCE_DIR "/Config");
  slow.setOverride("testEstimator", {{"gain", 1.f}});
  Config fast = Config::fromRoot(TESSERA_SOURCE_DIR "/Config");
  fast.setOverride("testEstimator", {{"gain", 10.f}});

  Cycle a(slow, modules);
  Cycle b(fast, modules);
  a.blackboard().provide<SensorData>().reading = 3.f;
  b.blackboard().provide<SensorData>().reading = 5.f;
  // Interleaved, as a simulated match runs its robots.
  a.run();
  b.run();
  a.run();
  EXPECT_FLOAT_EQ(a.blackboard().get<Estimate>().value, 3.f);
  EXPECT_FLOAT_EQ(b.blackboard().get<Estimate>().value, 50.f);
  EXPECT_NE(&a.blackboard().get<Estimate>(), &b.blackboard().get<Estimate>());
}

TEST(Isolation, ReadingAMissingRepresentationIsAnError)
{
  Blackboard blackboard;
  EXPECT_THROW(blackboard.get<Estimate>(), std::out_of_range);
  blackboard.provide<Estimate>().value = 1.f;
  EXPECT_FLOAT_EQ(blackboard.get<Estimate>().value, 1.f);
}
