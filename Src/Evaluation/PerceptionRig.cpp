#include "Evaluation/PerceptionRig.h"

#include "Simulator/RobotPlacement.h"

namespace tessera
{
std::map<std::string, std::string> PerceptionRig::imageProviders()
{
  return {{"FieldDimensions", "ConfigurationDataProvider"},   {"RobotDimensions", "ConfigurationDataProvider"},
          {"CameraCalibration", "ConfigurationDataProvider"}, {"CameraIntrinsics", "ConfigurationDataProvider"},
          {"CameraMatrix", "CameraMatrixProvider"},           {"ColourTable", "ColourTableProvider"},
          {"FieldBoundary", "FieldBoundaryProvider"}};
}

ModulesConfig PerceptionRig::modules()
{
  std::map<std::string, std::string> providers = imageProviders();
  providers.insert(
      {{"GoalPercept", "GoalPerceptor"}, {"LinePercept", "LinePerceptor"}, {"BallPercept", "BallPerceptor"}});
  return ModulesConfig{{"Image", "CameraInfo", "JointAngles", "FrameInfo", "TorsoMatrix", "InertialData",
                        "OdometryData", "GroundTruthRobotPose", "GroundTruthBall"},
                       providers};
}

PerceptionRig::PerceptionRig(Scene scene, const Config& config, int team, int number, const ModulesConfig& graph)
    : scene(std::move(scene)), world(this->scene), renderer(this->scene), index(findSceneRobot(world, team, number)),
      cycle(config, graph), robot(world, renderer, index, cycle.blackboard().get<CameraIntrinsics>())
{
}

void PerceptionRig::look(CameraId camera)
{
  robot.writeFrame(cycle.blackboard(), camera);
  cycle.run();
}

void PerceptionRig::look(const Pose2f& pose, float headYaw, float headPitch, CameraId camera)
{
  world.placeRobot(index, pose);
  world.robots()[static_cast<std::size_t>(index)].headYaw = headYaw;
  world.robots()[static_cast<std::size_t>(index)].headPitch = headPitch;
  look(camera);
}
} // namespace tessera
