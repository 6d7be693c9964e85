// The send interval of the budget policy, worked out by hand.
#include "Libs/Network/MessageBudget.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace tessera;

TEST(MessageBudget, TheBudgetAboveTheReserveIsSharedOverTimeAndRobots)
{
  const team::BudgetPolicy policy{40, 1.0};
  // 640 - 40 = 600 messages for 600 s and 5 robots: one each 5 s.
  EXPECT_DOUBLE_EQ(team::sendInterval(policy, 640, 600.0, 5), 5.0);
  // Half the robots penalized: each may send twice as often.
  EXPECT_DOUBLE_EQ(team::sendInterval(policy, 640, 600.0, 2), 2.0);
  // Never faster than minInterval, however much is left.
  EXPECT_DOUBLE_EQ(team::sendInterval(policy, 1200, 10.0, 5), 1.0);
  // One message above the reserve: 600 * 5 s.
  EXPECT_DOUBLE_EQ(team::sendInterval(policy, 41, 600.0, 5), 3000.0);
}

TEST(MessageBudget, AtTheReserveNothingIsSent)
{
  const team::BudgetPolicy policy{40, 1.0};
  EXPECT_TRUE(std::isinf(team::sendInterval(policy, 40, 600.0, 5)));
  EXPECT_TRUE(std::isinf(team::sendInterval(policy, 0, 600.0, 5)));
  EXPECT_TRUE(std::isinf(team::sendInterval(policy, -3, 600.0, 5)));
  // No robot counted (all penalized, as the packet says) is counted as one; no time left: minInterval.
  EXPECT_DOUBLE_EQ(team::sendInterval(policy, 640, 600.0, 0), 1.0);
  EXPECT_DOUBLE_EQ(team::sendInterval(policy, 640, -5.0, 5), 1.0);
}
