// One robot of a simulated scene running the perception on what its camera sees: the
// CameraMatrixProvider and behind it ColourTableProvider, FieldBoundaryProvider,
// GoalPerceptor, LinePerceptor and BallPerceptor, the Sim platform providing the rest (and
// the ground truth they are judged by). For perceptiondebug and the perception tests.
#pragma once

#include "Framework/Cycle.h"
#include "Platform/Sim/SimulatedRobot.h"
#include "Simulator/Scene.h"

namespace tessera
{
struct PerceptionRig
{
  /** The module graph: the platform's representations, the configuration's data, the perception. */
  static ModulesConfig modules();
  /** The providers up to the field boundary: the configuration's data, the camera matrix, the colour table. */
  static std::map<std::string, std::string> imageProviders();

  /**
   * Robot TEAM:NUMBER of `scene` (an error if it has none) with `config`'s parameters, running
   * `graph` (the perception by default; the compass evaluation runs its compass chain so).
   */
  PerceptionRig(Scene scene, const Config& config, int team = 1, int number = 1,
                const ModulesConfig& graph = modules());

  /** Renders what `camera` sees, the world as it is now, and runs the perception on it. */
  void look(CameraId camera = CameraId::upper);
  /** The same after putting the robot at `pose` (global frame) with its head turned so (rad). */
  void look(const Pose2f& pose, float headYaw, float headPitch, CameraId camera = CameraId::upper);

  template <typename T> const T& get() const { return cycle.blackboard().get<T>(); }

  Scene scene;
  World world;
  Renderer renderer;
  int index;
  Cycle cycle;
  SimulatedRobot robot;
};
} // namespace tessera
