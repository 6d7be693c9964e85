// The rules a simulated match is refereed by (the `match` section of Scenes/*.json): how
// long the game phases last, who kicks off, where the referee places robots, which SPL
// penalties are called, how often robots stumble and which ambiguity events happen. Times in
// seconds, rates per robot and minute of PLAYING. Defaults follow the SPL rules of 2012 where
// they say something.
#pragma once

#include "Framework/Representation.h"

#include <array>
#include <vector>

namespace tessera
{
/** Where robots stand in INITIAL. */
enum class StartPositions
{
  sideLines, // the SPL's: on the side lines of the own half, facing the field, two by two by number
  scene      // the scene's robot poses
};
TESSERA_ENUM(StartPositions, {StartPositions::sideLines, "sideLines"}, {StartPositions::scene, "scene"})

struct PenaltyRules
{
  float removalTime = 30.f; // s a penalized robot stays off the field (the SPL's standard removal penalty)
  bool leavingTheField =
      true; // penalize a robot whose ground point is further than leavingMargin beyond the field lines
  float leavingMargin = 0.15f; // m beyond the outer edge of a side or goal line
  bool illegalDefender = true; // penalize a field player (number > 1) standing in its own penalty area while PLAYING
  float illegalRate = 0.f; // random further penalties ("pushing", "ball holding": the referee's judgement) per minute

  /** Checks ranges (see Validation.h). */
  void validate() const;
};
TESSERA_SERIALIZE(PenaltyRules, removalTime, leavingTheField, leavingMargin, illegalDefender, illegalRate)

// Events that make the symmetric field ambiguous to a robot, as real matches do (the
// uniform-goal problem; definitions in Referee.h). Off unless `enabled`; these defaults are the
// default mix that simmatch --ambiguity switches on. Rates per robot and minute of PLAYING
// while the robot is upright, not penalized and its last such event at least minInterval s ago.
struct AmbiguityRules
{
  bool enabled = false;
  float kidnapRate = 1.f;      // mirror kidnaps: set down at the mirror image of its pose, its software told nothing
  float restartRate = 0.5f;    // restarts: the software restarts without a belief, the robot at a random pose
  float turnedGetUpRate = 1.f; // pushed over, it stands up turned by a random angle, its odometry unaware
  float minInterval = 15.f;    // s from one of a robot's events to its next
  float minTurn = 0.f;         // rad, a turned get-up's turn: its size uniform in [minTurn, maxTurn], either way
  float maxTurn = 3.1415927f;

  /** Checks ranges (see Validation.h). */
  void validate() const;
};
TESSERA_SERIALIZE(AmbiguityRules, enabled, kidnapRate, restartRate, turnedGetUpRate, minInterval, minTurn, maxTurn)

struct MatchRules
{
  float duration = 600.f;  // s of simulated time from the start (INITIAL) to FINISHED (one SPL half)
  float initialTime = 3.f; // s in INITIAL before the first READY
  float readyTime = 45.f;  // s at most in READY (SPL); it ends earlier once every robot stands at a legal position
  float settledTime = 1.f; // s a robot must stand still at a legal position to count as placed in READY
  float setTime = 5.f;     // s in SET
  StartPositions startPositions = StartPositions::sideLines;
  int kickOffTeam = 1;         // kicks off first; after a goal the team that conceded it
  bool manualPlacement = true; // at SET the referee places robots standing at illegal positions
  // Where manual placement puts a robot, by player number (1 is the keeper): [x, y, rotation]
  // in its team's field frame, x and y as fractions of the field's half length and half width.
  std::vector<std::array<float, 3>> kickOffPlacement = {{-0.9f, 0.f, 0.f},   {-0.12f, 0.f, 0.f}, {-0.5f, 0.4f, 0.f},
                                                        {-0.5f, -0.4f, 0.f}, {-0.3f, 0.7f, 0.f}, {-0.3f, -0.7f, 0.f}};
  std::vector<std::array<float, 3>> defendingPlacement = {{-0.9f, 0.f, 0.f},   {-0.4f, 0.f, 0.f},  {-0.6f, 0.4f, 0.f},
                                                          {-0.6f, -0.4f, 0.f}, {-0.4f, 0.7f, 0.f}, {-0.4f, -0.7f, 0.f}};
  float ballOutBack =
      1.f; // m: a ball out of the field is put back this far towards the goal of the team that touched it last
  float ballOutInset = 0.2f;  // m inside the side line where it is put back
  float randomFallRate = 0.f; // falls per minute of PLAYING on top of those from collisions (a stumble)
  PenaltyRules penalties;
  AmbiguityRules ambiguity;

  /** Checks ranges and sizes (see Validation.h). */
  void validate() const;
};
TESSERA_SERIALIZE(MatchRules, duration, initialTime, readyTime, settledTime, setTime, startPositions, kickOffTeam,
                  manualPlacement, kickOffPlacement, defendingPlacement, ballOutBack, ballOutInset, randomFallRate,
                  penalties, ambiguity)
} // namespace tessera
