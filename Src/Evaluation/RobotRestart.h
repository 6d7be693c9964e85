// A robot's software restarted in the middle of a match, as after a crash: a fresh Cycle
// (blackboard, modules, their state) of the same configuration, with two differences a real
// restart has. The SelfLocator starts without a belief (particles uniform on the carpet: the
// robot does not know where it was put down). The BackgroundMatcher loads the ring the robot
// had learned until the crash: a robot saves its knowledge base to disk (saveModel) and
// loads it at start, so that is what survives; here it is the ring at the moment of the crash
// (a robot saving every saveInterval s would lose at most that much learning). Nothing else
// survives; the body (SimulatedRobot, World) is untouched.
#pragma once

#include "Framework/Cycle.h"

#include <filesystem>
#include <memory>

namespace tessera
{
/**
 * The restarted cycle of the robot whose cycle was `old`. `ringFile` is where the learned ring
 * is put for the new BackgroundMatcher to load (removed again once it has); unused if `old`
 * has no BackgroundModel.
 */
std::unique_ptr<Cycle> restartedCycle(const Cycle& old, const ModulesConfig& modules,
                                      const std::filesystem::path& ringFile);
} // namespace tessera
