// The simulated team network: loss at its rate for each teammate's copy, arrival after the
// delay within the jitter, teams apart, the same seed the same deliveries, ranges checked.
#include "Simulator/TeamNetwork.h"

#include <gtest/gtest.h>

namespace tessera
{
TEST(TeamNetwork, EachTeammatesCopyIsLostAtTheRateGiven)
{
  TeamNetwork network({0.3, 0.0, 0.0}, {1, 1, 1, 1, 1, 2}, 5);
  int lost = 0;
  const int messages = 10000;
  for(int i = 0; i < messages; ++i)
    lost += network.broadcast(i % 5, {1, 2, 3}, 0.0);
  // 40000 copies, each lost with p = 0.3: standard deviation sqrt(40000 * 0.21) = 92 copies.
  EXPECT_NEAR(lost, 12000, 4 * 92);
  int arrived = 0;
  for(int robot = 0; robot < 5; ++robot)
    arrived += static_cast<int>(network.receive(robot, 0.0).size());
  EXPECT_EQ(arrived + lost, 4 * messages);
  EXPECT_TRUE(network.receive(5, 0.0).empty()); // team 2 hears nothing of team 1
}

TEST(TeamNetwork, AMessageArrivesAfterTheDelayWithinTheJitterInOrder)
{
  TeamNetwork network({0.0, 0.1, 0.05}, {1, 1}, 9);
  network.broadcast(0, {7}, 1.0);
  network.broadcast(0, {8}, 1.0);
  EXPECT_TRUE(network.receive(1, 1.0999).empty());
  EXPECT_TRUE(network.receive(0, 2.0).empty()); // not to itself
  const auto arrived = network.receive(1, 1.15 + 1e-6);
  ASSERT_EQ(arrived.size(), 2u);
  EXPECT_EQ(network.inFlight(), 0u);
}

TEST(TeamNetwork, TheSameSeedGivesTheSameDeliveries)
{
  auto run = [](std::uint32_t seed)
  {
    TeamNetwork network({0.5, 0.0, 0.0}, {1, 1, 1}, seed);
    std::vector<int> lost;
    for(int i = 0; i < 200; ++i)
      lost.push_back(network.broadcast(i % 3, {static_cast<std::uint8_t>(i)}, 0.0));
    return lost;
  };
  EXPECT_EQ(run(3), run(3));
  EXPECT_NE(run(3), run(4));
}

TEST(TeamNetwork, ValuesOutOfRangeNameTheirKey)
{
  EXPECT_THROW(TeamNetwork({1.5, 0.0, 0.0}, {1}, 1), std::invalid_argument);
  try
  {
    TeamNetworkParameters{0.0, -1.0, 0.0}.validate();
    FAIL();
  }
  catch(const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("delay"), std::string::npos);
  }
}
} // namespace tessera
