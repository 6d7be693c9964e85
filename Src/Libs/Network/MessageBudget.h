// When a robot may send its next team message so that its team stays inside the SPL's
// message budget for the whole game (GameController3's messagesPerTeam: 1200 a game, 60 more
// per minute of extra time; the GameController counts every message it hears and sends the
// rest in TeamInfo::messageBudget). The team's remaining budget, less a reserve, is shared
// evenly over the game time still to play and the robots still sending: each robot waits
//   interval = max(minInterval, secondsLeft * robotsSending / (budgetLeft - reserve)).
// Since the interval is worked out again from each packet's budget, a team that spends more
// than planned (clock stopped in READY/SET, a teammate that sends too often) sends less
// afterwards, and at the reserve it stops: the budget is never overspent by more than the
// messages in flight between two GameController packets, which the reserve covers.
#pragma once

namespace tessera::team
{
struct BudgetPolicy
{
  int reserve = 40;        // messages left unspent for those in flight and for a stray restart
  double minInterval = 1.; // s between two messages of one robot at the most generous
};

/** Seconds until a robot may send again; infinite when the budget is down to the reserve. */
double sendInterval(const BudgetPolicy& policy, int budgetLeft, double secondsLeft, int robotsSending);
} // namespace tessera::team
