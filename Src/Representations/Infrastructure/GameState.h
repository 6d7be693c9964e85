// What the referee (the GameController in a real game) says: the game phase, who kicks
// off, whether this robot is penalized, the score. Written by the platform.
#pragma once

#include "Framework/Representation.h"

namespace tessera
{
enum class GamePhase
{
  initial,
  ready,
  set,
  playing,
  finished
};
TESSERA_ENUM(GamePhase, {GamePhase::initial, "initial"}, {GamePhase::ready, "ready"}, {GamePhase::set, "set"},
             {GamePhase::playing, "playing"}, {GamePhase::finished, "finished"})

struct GameState
{
  GamePhase phase = GamePhase::initial;
  int team = 1;   // this robot's team (1 or 2)
  int number = 1; // this robot's player number; 1 is the keeper
  bool ownKickOff = false;
  bool penalized = false;
  double secondsRemaining = 0.0;
  int ownScore = 0;
  int opponentScore = 0;
};
TESSERA_REPRESENTATION(GameState, phase, team, number, ownKickOff, penalized, secondsRemaining, ownScore, opponentScore)
} // namespace tessera
