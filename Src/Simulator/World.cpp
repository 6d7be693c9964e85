#include "Simulator/World.h"

#include "Libs/Math/Angle.h"
#include "Simulator/OdeScene.h"
#include "Tools/Geometry/CameraChain.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace tessera
{
namespace
{
constexpr double ballRestSpeed = 1e-6; // m/s: a ball whose surface moves slower than this is at rest

Eigen::Vector2f closestPoint(const Obstacle& o, const Eigen::Vector2f& p)
{
  const Eigen::Vector2f ab = o.b - o.a;
  const float l2 = ab.squaredNorm();
  const float t = l2 > 0.f ? std::clamp((p - o.a).dot(ab) / l2, 0.f, 1.f) : 0.f;
  return o.a + t * ab;
}
} // namespace

World::~World() = default;

int World::findRobot(int team, int number) const
{
  for(std::size_t i = 0; i < robots_.size(); ++i)
    if(robots_[i].team == team && robots_[i].number == number)
      return static_cast<int>(i);
  return -1;
}

float World::gaussian(float sigma)
{
  return tessera::gaussian(random_, sigma);
}

void World::placeRobot(int index, const Pose2f& pose)
{
  SimulatedNao& robot = robots_.at(static_cast<std::size_t>(index));
  robot.pose = pose;
  robot.walkedSpeed = Pose2f();
  robot.posture = NaoPosture::upright;
  robot.fallPitch = robot.fallRoll = 0.f;
  robot.swayRoll = robot.swayPitch = 0.f;
  robot.stepPhase = 0.0;
  ode->bodies[static_cast<std::size_t>(index)].noise.envelope = 0.f;
  robot.kickTime = -1.0;
  moveBody(index);
}

void World::turnRobot(int index, float angle)
{
  Pose2f& pose = robots_.at(static_cast<std::size_t>(index)).pose;
  pose.rotation = normalizeAngle(pose.rotation + angle);
  moveBody(index);
}

void World::moveBody(int index)
{
  const Eigen::Isometry3f t = torsoPose(index);
  dBodyID body = ode->bodies[static_cast<std::size_t>(index)].body;
  dBodySetPosition(body, t.translation().x(), t.translation().y(), t.translation().z());
  const Eigen::Quaternionf q(t.rotation());
  const dReal wxyz[4] = {q.w(), q.x(), q.y(), q.z()};
  dBodySetQuaternion(body, wxyz);
  dBodySetLinearVel(body, 0, 0, 0);
  dBodySetAngularVel(body, 0, 0, 0);
}

BallState World::ball() const
{
  BallState b;
  const dReal* p = dBodyGetPosition(ode->ball);
  const dReal* v = dBodyGetLinearVel(ode->ball);
  const dReal* q = dBodyGetQuaternion(ode->ball);
  b.position = Eigen::Vector3f(static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2]));
  b.velocity = Eigen::Vector3f(static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]));
  b.orientation = Eigen::Quaternionf(static_cast<float>(q[0]), static_cast<float>(q[1]), static_cast<float>(q[2]),
                                     static_cast<float>(q[3]));
  return b;
}

void World::setBall(const Eigen::Vector2f& position, const Eigen::Vector2f& velocity)
{
  const float r = scene_.field.ballRadius;
  dBodySetPosition(ode->ball, position.x(), position.y(), r);
  dBodySetLinearVel(ode->ball, velocity.x(), velocity.y(), 0);
  dBodySetAngularVel(ode->ball, -velocity.y() / r, velocity.x() / r, 0); // rolling, not sliding
}

Eigen::Isometry3f World::torsoPose(int index) const
{
  return robots_.at(static_cast<std::size_t>(index)).torso(scene_.walk.standHipHeight);
}

Eigen::Isometry3f World::bodyPose(std::size_t index) const
{
  SimulatedNao unswayed = robots_[index];
  unswayed.swayRoll = unswayed.swayPitch = 0.f;
  return unswayed.torso(scene_.walk.standHipHeight);
}

Eigen::Isometry3f World::torsoInRobot(int index) const
{
  const Pose2f& pose = robots_.at(static_cast<std::size_t>(index)).pose;
  const Eigen::Isometry3f ground = Eigen::Translation3f(pose.translation.x(), pose.translation.y(), 0.f) *
                                   Eigen::AngleAxisf(pose.rotation, Eigen::Vector3f::UnitZ());
  return ground.inverse() * torsoPose(index);
}

Eigen::Isometry3f World::cameraPose(int index, bool upper) const
{
  const SimulatedNao& robot = robots_.at(static_cast<std::size_t>(index));
  // The body's dimensions are the nominal ones; only the cameras' mount is off (robot.mount).
  return cameraPoseInRobot(torsoPose(index), robot.headYaw, robot.headPitch, dimensions_, robot.mount,
                           upper ? CameraId::upper : CameraId::lower);
}

RenderState World::renderState() const
{
  RenderState state;
  state.time = time_;
  for(std::size_t i = 0; i < robots_.size(); ++i)
    state.robots.push_back(
        {robots_[i].team, robots_[i].number, torsoPose(static_cast<int>(i)), robots_[i].headYaw, robots_[i].headPitch});
  const BallState b = ball();
  state.ballPosition = b.position;
  state.ballOrientation = b.orientation;
  state.lightGain = lightGain(scene_.light.schedule, time_);
  state.people = spectators_.at(time_);
  return state;
}

void World::resolveCollisions(std::vector<Pose2f>& previous)
{
  const float dt = static_cast<float>(stepSize);
  const std::size_t count = robots_.size();
  std::vector<std::set<int>> touching(count);
  std::vector<float> hardest(count, 0.f);
  std::vector<Eigen::Vector2f> hardestDirection(count, Eigen::Vector2f::Zero());
  auto velocity = [&](std::size_t i)
  { return Eigen::Vector2f((robots_[i].pose.translation - previous[i].translation) / dt); };
  auto note = [&](std::size_t i, int what, const Eigen::Vector2f& normal, float approach)
  {
    touching[i].insert(what);
    if(!ode->bodies[i].touching.count(what) && approach > hardest[i])
      hardest[i] = approach, hardestDirection[i] = normal;
  };
  // A few relaxation rounds; each pushes footprints out of posts, nets and each other.
  for(int round = 0; round < 3; ++round)
  {
    for(std::size_t i = 0; i < count; ++i)
      for(std::size_t o = 0; o < ode->obstacles.size(); ++o)
      {
        const Obstacle& obstacle = ode->obstacles[o];
        Eigen::Vector2f& p = robots_[i].pose.translation;
        const Eigen::Vector2f d = p - closestPoint(obstacle, p);
        const float distance = d.norm(), overlap = footprintRadius + obstacle.radius - distance;
        if(overlap <= 0.f || distance < 1e-6f)
          continue;
        const Eigen::Vector2f normal = d / distance; // from the obstacle to the robot
        if(round == 0)
          note(i, static_cast<int>(o), normal, -velocity(i).dot(normal));
        p += overlap * normal;
      }
    for(std::size_t i = 0; i < count; ++i)
      for(std::size_t j = i + 1; j < count; ++j)
      {
        Eigen::Vector2f& p = robots_[i].pose.translation;
        Eigen::Vector2f& q = robots_[j].pose.translation;
        const Eigen::Vector2f d = p - q;
        const float distance = d.norm(), overlap = 2.f * footprintRadius - distance;
        if(overlap <= 0.f || distance < 1e-6f)
          continue;
        const Eigen::Vector2f normal = d / distance; // from j to i
        if(round == 0)
        {
          const float approach = -(velocity(i) - velocity(j)).dot(normal);
          note(i, -1 - static_cast<int>(j), normal, approach);
          note(j, -1 - static_cast<int>(i), -normal, approach);
        }
        p += 0.5f * overlap * normal;
        q -= 0.5f * overlap * normal;
      }
  }
  for(std::size_t i = 0; i < count; ++i)
  {
    if(robots_[i].posture == NaoPosture::upright && hardest[i] > scene_.fall.fallSpeed &&
       std::uniform_real_distribution<float>(0.f, 1.f)(random_) < scene_.fall.fallProbability)
      fall(robots_[i], hardestDirection[i]);
    ode->bodies[i].touching = std::move(touching[i]);
  }
}

void World::noteBallTouches()
{
  ballTouches_.clear();
  ballToucher_ = kicker_;
  float deepest = -1.f;
  for(std::size_t i = 0; i < robots_.size(); ++i)
  {
    const float depth = ode->bodies[i].ballDepth;
    if(depth >= 0.f || kicker_ == static_cast<int>(i))
      ballTouches_.push_back(static_cast<int>(i));
    if(kicker_ < 0 && depth > deepest)
      deepest = depth, ballToucher_ = static_cast<int>(i);
  }
}

void World::settleBall()
{
  // A ball left alone on the carpet never quite stops in ODE: the soft contact rows take a
  // fixed fraction of what is left of its motion each step, so its velocities decay
  // geometrically into subnormal numbers within a second, and on those the pivoting of
  // dWorldStep's LCP solver breaks down ("LCP internal error, s <= 0"). Stopped exactly,
  // it rests on the carpet as the solver expects.
  const dReal* v = dBodyGetLinearVel(ode->ball);
  const dReal* w = dBodyGetAngularVel(ode->ball);
  if(dCalcVectorLength3(v) < ballRestSpeed && dCalcVectorLength3(w) * scene_.field.ballRadius < ballRestSpeed)
  {
    dBodySetLinearVel(ode->ball, 0, 0, 0);
    dBodySetAngularVel(ode->ball, 0, 0, 0);
  }
}

void World::step()
{
  const std::size_t count = robots_.size();
  std::vector<Pose2f> previous(count);
  std::vector<Eigen::Isometry3f> before(count);
  kicker_ = -1;
  for(std::size_t i = 0; i < count; ++i)
  {
    previous[i] = robots_[i].pose;
    before[i] = bodyPose(i);
    stepRobot(robots_[i], i);
  }
  resolveCollisions(previous);
  for(std::size_t i = 0; i < count; ++i)
  {
    sway(robots_[i], i);
    sense(robots_[i], i);
  }

  // Kinematic bodies move with the velocity that takes them to their new pose, so that
  // ODE's contacts hand that velocity on to the ball they touch.
  const double dt = stepSize;
  for(std::size_t i = 0; i < count; ++i)
  {
    const Eigen::Isometry3f after = bodyPose(i);
    const Eigen::Vector3f v = (after.translation() - before[i].translation()) / static_cast<float>(dt);
    const Eigen::AngleAxisf turn(after.rotation() * before[i].rotation().transpose());
    const Eigen::Vector3f w = turn.axis() * turn.angle() / static_cast<float>(dt);
    dBodySetLinearVel(ode->bodies[i].body, v.x(), v.y(), v.z());
    dBodySetAngularVel(ode->bodies[i].body, w.x(), w.y(), w.z());
  }
  ode->collideBall();
  noteBallTouches();
  dWorldStep(ode->world, dt);
  dJointGroupEmpty(ode->contacts);
  settleBall();
  for(std::size_t i = 0; i < count; ++i)
  {
    // Put the bodies exactly where the walk model says, not where ODE's integration left them.
    const Eigen::Isometry3f t = bodyPose(i);
    dBodySetPosition(ode->bodies[i].body, t.translation().x(), t.translation().y(), t.translation().z());
    const Eigen::Quaternionf q(t.rotation());
    const dReal wxyz[4] = {q.w(), q.x(), q.y(), q.z()};
    dBodySetQuaternion(ode->bodies[i].body, wxyz);
  }
  time_ += dt;
  ++steps_;
}
} // namespace tessera
