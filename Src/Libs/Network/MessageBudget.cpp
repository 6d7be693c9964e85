#include "Libs/Network/MessageBudget.h"

#include <algorithm>
#include <limits>

namespace tessera::team
{
double sendInterval(const BudgetPolicy& policy, int budgetLeft, double secondsLeft, int robotsSending)
{
  const int spendable = budgetLeft - policy.reserve;
  if(spendable <= 0)
    return std::numeric_limits<double>::infinity();
  return std::max(policy.minInterval,
                  std::max(0.0, secondsLeft) * std::max(1, robotsSending) / static_cast<double>(spendable));
}
} // namespace tessera::team
