// The GameController of a simulated match: it writes what the Referee decided as the real
// GameController's packet (RoboCupGameControlData version 18, Libs/Network/GameControlData.h),
// so that simulated robots read their game state through the same decoder as at a competition,
// and it keeps each team's message budget, counting the team messages the robots send.
//
// The packet is handed to the robots as bytes in the process, once before every robot frame,
// not over loopback UDP: the bytes are the same, but a socket would let the operating system's
// scheduling decide which frame a packet reaches, and matches would no longer be repeatable.
// The real GameController sends at 2 Hz; the simulated one sends each frame (30 Hz) so that a
// robot learns of a change at the frame it would have learned of it before the packets existed.
//
// What it says: the two teams by their simulator team numbers (1, 2: teams[0] is team 1, which
// defends the goal at -x), playersPerTeam the most robots a team has, the players a team lacks
// as substitutes; the referee's phase (no set plays: SET_PLAY_NONE), the kick-off team as the
// kicking team, secsRemaining and the secondary time (left of READY or SET) rounded up as the
// GameController rounds them, the scores, each penalized robot's penalty (leaving the field,
// illegal position for an illegal defender, player pushing for the random calls) and the seconds
// until its return; firstHalf 0 (a match is played as the last half of its game) and a budget of
// one message a second of match per team (the SPL's 1200 for two 10-minute halves).
#pragma once

#include "Libs/Network/GameControlData.h"
#include "Simulator/Referee.h"

#include <array>
#include <cstdint>
#include <vector>

namespace tessera
{
/** What a team did with its budget in a match (written into report.json). */
struct TeamBudgetCount
{
  int team = 1;
  int budget = 0;     // messages allowed in the match
  int left = 0;       // of them at the end
  int sent = 0;       // messages the team's robots sent
  int overBudget = 0; // of them sent while the budget was spent (the GameController would void the team's goals)
  int oversize = 0;   // of them longer than 128 bytes (the same)
  int largest = 0;    // bytes of the longest
  int delivered = 0;  // copies that reached a teammate (a broadcast reaches each teammate or not)
  int lost = 0;       // copies the network lost
};
TESSERA_SERIALIZE(TeamBudgetCount, team, budget, left, sent, overBudget, oversize, largest, delivered, lost)

class SimulatedGameController
{
public:
  explicit SimulatedGameController(const Referee& referee, const World& world);

  /** The packet for now (each call is the next packet: its packetNumber counts on). */
  std::vector<std::uint8_t> packet();
  /** The same as data, without counting a packet. */
  gc::GameControlData data() const;

  /** A robot of `team` sent a team message of `bytes` bytes: counts it against the budget. */
  void teamMessageSent(int team, std::size_t bytes);
  TeamBudgetCount& count(int team) { return counts[static_cast<std::size_t>(team - 1)]; }
  const TeamBudgetCount& count(int team) const { return counts[static_cast<std::size_t>(team - 1)]; }

private:
  const Referee& referee;
  const World& world;
  std::uint8_t packetNumber = 0;
  std::array<TeamBudgetCount, 2> counts;
};
} // namespace tessera
