// What the referee's tests share: a scene to referee and stepping it as the match runner does.
#pragma once

#include "Simulator/Referee.h"

#include <vector>

namespace tessera::refereeSteps
{
/** Lab2012 with the given robots (team, number, global pose) and default rules without stumbles or random calls. */
inline Scene scene(const std::vector<SceneRobot>& robots)
{
  Scene s = loadScene(TESSERA_SOURCE_DIR "/Scenes/Lab2012.json");
  s.robots = robots;
  s.match = MatchRules{};
  s.match.startPositions = StartPositions::scene;
  s.fall.fallProbability = 0.f;
  return s;
}

/** Steps world and referee as the match runner does, until `time` (s) or the end. */
inline void runUntil(World& world, Referee& referee, double time)
{
  while(world.time() < time - 1e-9 && !referee.finished())
  {
    referee.prepareStep();
    world.step();
    referee.update();
  }
}
} // namespace tessera::refereeSteps
