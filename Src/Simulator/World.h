// The simulated world: an ODE world stepped at a fixed 10 ms with the carpet, the goals
// (posts, crossbar, frame and net as collision shapes), the room's walls if the scene has
// them, the ball (rolling friction) and simulated NAOs. A NAO is a kinematic ODE body (torso,
// legs and head as collision shapes that push the ball) moved by a walk model with noise;
// against posts, nets, walls and other robots it is blocked by its circular footprint, and
// a hard enough collision can make it fall. Each step it records which robots touched the
// ball (ODE's contacts, kicks) for the referee's last touch. Its torso rocks with the steps, its cameras sit
// off the nominal mount and its sensors (inertial unit, head joints, odometry) err as the
// scene's noise model says. Deterministic: everything random comes from the world's own
// generator and each robot's noise generators (NoiseModel.h), all seeded by the scene.
#pragma once

#include "Libs/Math/Pose2f.h"
#include "Representations/Configuration/CameraCalibration.h"
#include "Representations/Configuration/RobotDimensions.h"
#include "Simulator/Renderer.h"
#include "Simulator/Scene.h"
#include "Simulator/Spectators.h"

#include <Eigen/Geometry>
#include <memory>
#include <random>
#include <vector>

namespace tessera
{
struct OdeScene;

/** What a robot is asked to do; applied from the next step on. */
struct NaoCommand
{
  Pose2f walkSpeed;      // rotation: rad/s; translation: m/s, robot frame (x forward, y left)
  bool kick = false;     // starts a kick if none is running and the robot is up
  float headYaw = 0.f;   // rad, targets, clipped to the NAO's limits
  float headPitch = 0.f; // positive: down
  float headSpeed = 4.f; // rad/s, at most the NAO's joint speeds
};

enum class NaoPosture
{
  upright,
  lying,     // fallen, waiting
  standingUp // getting up
};

/** A simulated NAO's state; the world owns it, tests and the platform read it. */
struct SimulatedNao
{
  int team = 1;
  int number = 1;
  NaoCommand command;

  // Ground truth
  Pose2f pose;        // global frame, the ground point below the hip centre
  Pose2f walkedSpeed; // what the walk engine currently executes (after limits and acceleration)
  float headYaw = 0.f, headPitch = 0.f;
  NaoPosture posture = NaoPosture::upright;
  float fallPitch = 0.f;    // rad the torso is tipped about its y axis (+pi/2: face down)
  float fallRoll = 0.f;     // rad about its x axis
  float swayRoll = 0.f;     // rad the torso rocks about its x axis while walking (after the fall's tip)
  float swayPitch = 0.f;    // rad about its y axis, positive: forward
  double stepPhase = 0.0;   // steps since the walk started; its fraction says where in the step
  double postureTime = 0.0; // s in the current fall phase
  double kickTime = -1.0;   // s since the kick started, negative: not kicking
  int falls = 0;
  CameraCalibration mount; // how its cameras really sit off the nominal mount (unknown to the robot)

  // Sensors
  Pose2f odometry;          // accumulated odometry (noisy), in the odometry's own frame
  float inertialRoll = 0.f; // rad, the torso's tilt against gravity as the inertial unit reports it
  float inertialPitch = 0.f;
  float headYawNoise = 0.f; // rad the head joints' sensors read off the true angles this step
  float headPitchNoise = 0.f;

  /** Torso frame (origin: hip centre) -> global. */
  Eigen::Isometry3f torso(float standHipHeight) const;
};

struct BallState
{
  Eigen::Vector3f position = Eigen::Vector3f::Zero();
  Eigen::Vector3f velocity = Eigen::Vector3f::Zero();
  Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();
};

/** NAO head joint limits and speeds (Aldebaran's data for the V4 and later). */
struct NaoHeadLimits
{
  static constexpr float minYaw = -2.0857f, maxYaw = 2.0857f;
  static constexpr float minPitch = -0.6720f, maxPitch = 0.5149f; // up, down
  static constexpr float maxYawSpeed = 8.26f, maxPitchSpeed = 7.19f;
};

class World
{
public:
  static constexpr double stepSize = 0.01;        // s
  static constexpr float footprintRadius = 0.11f; // m, a NAO's extent on the ground when blocked

  explicit World(const Scene& scene, const RobotDimensions& dimensions = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /** Advances the world by one fixed step. */
  void step();

  double time() const { return time_; }
  std::int64_t steps() const { return steps_; }
  const Scene& scene() const { return scene_; }
  const RobotDimensions& dimensions() const { return dimensions_; }

  std::vector<SimulatedNao>& robots() { return robots_; }
  const std::vector<SimulatedNao>& robots() const { return robots_; }
  /** Index of the robot with that team and number, -1 if there is none. */
  int findRobot(int team, int number) const;
  /** Puts a robot at a pose, upright and standing still (placement by a referee or a test). */
  void placeRobot(int index, const Pose2f& pose);
  /** Turns a robot's true pose by `angle` (rad) where it stands; odometry, posture and motion know nothing of it. */
  void turnRobot(int index, float angle);

  BallState ball() const;
  void setBall(const Eigen::Vector2f& position, const Eigen::Vector2f& velocity = Eigen::Vector2f::Zero());
  /** Robots (indices, ascending) that touched the ball in the last step: ODE found a contact
      between the ball and one of their shapes, or their kick hit it (the foot reaches beyond
      the shapes, and the kick sets the ball's velocity without a contact). */
  const std::vector<int>& ballTouches() const { return ballTouches_; }
  /** Of those, the one that moved the ball: the kicker if a kick hit it (a kick sets the
      ball's velocity, whatever the contacts do), else the deepest contact; -1: nobody. */
  int ballToucher() const { return ballToucher_; }
  /** The robot whose kick hit the ball in the last step, -1: none. */
  int ballKicker() const { return kicker_; }

  /** Torso frame -> global of robot `index`. */
  Eigen::Isometry3f torsoPose(int index) const;
  /** Torso frame -> robot frame (origin: the ground point below the hip centre, x along the heading). */
  Eigen::Isometry3f torsoInRobot(int index) const;
  /** Camera frame (NAO convention) -> global of robot `index`: its true pose, mount error included. */
  Eigen::Isometry3f cameraPose(int index, bool upper) const;
  /** Everything the renderer draws, as it is now (the lights and the people included). */
  RenderState renderState() const;

  /** The generator all noise comes from (exposed for the platform's sensor noise). */
  std::mt19937& random() { return random_; }

private:
  /** Puts robot `index`'s ODE body where its pose says, at rest. */
  void moveBody(int index);
  void stepRobot(SimulatedNao& robot, std::size_t index);
  void resolveCollisions(std::vector<Pose2f>& previous);
  void fall(SimulatedNao& robot, const Eigen::Vector2f& pushDirection);
  void settleBall();
  /** From this step's ODE contacts and kick: ballTouches_ and ballToucher_. */
  void noteBallTouches();
  /** The collision shapes' pose: the torso's without the sway, which the legs take up so the feet stay put. */
  Eigen::Isometry3f bodyPose(std::size_t index) const;
  void sway(SimulatedNao& robot, std::size_t index);
  void sense(SimulatedNao& robot, std::size_t index);
  float gaussian(float sigma);

  Scene scene_;
  RobotDimensions dimensions_;
  std::vector<SimulatedNao> robots_; // what the world shows of each robot; the rest of it is ode->bodies
  std::mt19937 random_;
  double time_ = 0.0;
  std::int64_t steps_ = 0;
  std::vector<int> ballTouches_;
  int ballToucher_ = -1;
  int kicker_ = -1;       // the robot whose kick hit the ball in this step, or -1
  Spectators spectators_; // where the people are at a time (from the scene and its seed alone)
  std::unique_ptr<OdeScene> ode;
};
} // namespace tessera
