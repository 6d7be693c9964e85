#include "Simulator/World.h"

#include "Tools/Geometry/CameraChain.h"
#include "Libs/Math/Angle.h"

#include <ode/ode.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace tessera
{
namespace
{
/** ODE's process-wide initialization, done once however many worlds there are. */
void initializeOde()
{
  struct Library
  {
    Library() { dInitODE2(0); }
    ~Library() { dCloseODE(); }
  };
  static Library library; // the one piece of process state: ODE's own, initialized thread-safely
}

enum class Material
{
  carpet,
  goal,
  net,
  wall,
  robot,
  ball
};

constexpr float lyingHipHeight = 0.07f; // m, hip centre above the ground of a fallen NAO
constexpr double ballRestSpeed = 1e-6;  // m/s: a ball whose surface moves slower than this is at rest
constexpr float fallDuration = 0.4f;    // s from upright to lying

/** A static obstacle for the robots' footprints: a vertical post or a wall segment (net). */
struct Obstacle
{
  Eigen::Vector2f a, b; // a == b: a post
  float radius = 0.f;
};

Eigen::Vector2f closestPoint(const Obstacle& o, const Eigen::Vector2f& p)
{
  const Eigen::Vector2f ab = o.b - o.a;
  const float l2 = ab.squaredNorm();
  const float t = l2 > 0.f ? std::clamp((p - o.a).dot(ab) / l2, 0.f, 1.f) : 0.f;
  return o.a + t * ab;
}
} // namespace

struct World::Ode
{
  dWorldID world = nullptr;
  dSpaceID space = nullptr; // static geometry
  dJointGroupID contacts = nullptr;
  dBodyID ball = nullptr;
  dGeomID ballGeom = nullptr;
  float ballRho = 0.f;
  std::vector<dBodyID> robotBodies;
  std::vector<std::vector<dGeomID>> robotGeoms;
  std::vector<Obstacle> obstacles;
  std::vector<std::set<int>> touching; // per robot: obstacles (index) and robots (-1 - index) touched last step
  std::vector<Material> materials;     // indexed by the geom's data
  std::vector<int> owners;             // indexed by the geom's data: the robot a shape belongs to, or -1
  std::vector<float> ballDepth;        // per robot: deepest contact with the ball this step, negative: none

  static void nearCallback(void* data, dGeomID a, dGeomID b)
  {
    static_cast<Ode*>(data)->contact(a, b);
  }

  void contact(dGeomID a, dGeomID b)
  {
    dContactGeom geoms[4];
    const int n = dCollide(a, b, 4, geoms, sizeof(dContactGeom));
    const dGeomID other = a == ballGeom ? b : a;
    const std::size_t id = reinterpret_cast<std::size_t>(dGeomGetData(other));
    const Material material = materials[id];
    if(owners[id] >= 0)
      for(int i = 0; i < n; ++i)
      {
        float& depth = ballDepth[static_cast<std::size_t>(owners[id])];
        depth = std::max(depth, static_cast<float>(geoms[i].depth));
      }
    for(int i = 0; i < n; ++i)
    {
      dContact c{};
      c.geom = geoms[i];
      c.surface.mode = dContactBounce | dContactSoftCFM | dContactApprox1;
      c.surface.soft_cfm = 1e-5;
      switch(material)
      {
        case Material::carpet:
        {
          c.surface.mode |= dContactRolling;
          c.surface.mu = 1.0;
          c.surface.rho = ballRho;
          // ODE limits friction and rolling torque per contact axis; with the first axis
          // along the ball's motion, the deceleration points back along the path (with the
          // world's axes, each component stopped on its own and the path bent).
          const dReal* v = dBodyGetLinearVel(ball);
          const dReal speed = std::hypot(v[0], v[1]);
          if(speed > 1e-6)
          {
            c.surface.mode |= dContactFDir1;
            c.fdir1[0] = v[0] / speed;
            c.fdir1[1] = v[1] / speed;
            c.fdir1[2] = 0;
          }
          c.surface.bounce = 0.1;
          c.surface.bounce_vel = 0.2;
          break;
        }
        case Material::goal:
          c.surface.mu = 0.2;
          c.surface.bounce = 0.6;
          c.surface.bounce_vel = 0.05;
          break;
        case Material::net:
          c.surface.mu = 0.8;
          c.surface.bounce = 0.05;
          c.surface.bounce_vel = 0.5;
          break;
        case Material::wall:
          c.surface.mu = 0.3;
          c.surface.bounce = 0.5;
          c.surface.bounce_vel = 0.05;
          break;
        default:
          c.surface.mu = 0.3;
          c.surface.bounce = 0.3;
          c.surface.bounce_vel = 0.05;
          break;
      }
      const dJointID joint = dJointCreateContact(world, contacts, &c);
      dJointAttach(joint, dGeomGetBody(c.geom.g1), dGeomGetBody(c.geom.g2));
    }
  }

  dGeomID tag(dGeomID geom, Material material, int owner = -1)
  {
    dGeomSetData(geom, reinterpret_cast<void*>(materials.size()));
    materials.push_back(material);
    owners.push_back(owner);
    return geom;
  }

  ~Ode()
  {
    for(auto& geoms : robotGeoms)
      for(dGeomID g : geoms)
        dGeomDestroy(g);
    if(ballGeom)
      dGeomDestroy(ballGeom);
    if(contacts)
      dJointGroupDestroy(contacts);
    if(space)
      dSpaceDestroy(space); // destroys the geoms in it
    if(world)
      dWorldDestroy(world); // and the bodies
  }
};

Eigen::Isometry3f SimulatedNao::torso(float standHipHeight) const
{
  float height = standHipHeight;
  if(posture != NaoPosture::upright)
  {
    const float tipped = std::max(std::abs(fallPitch), std::abs(fallRoll)) / (0.5f * pi);
    height = standHipHeight + (lyingHipHeight - standHipHeight) * std::clamp(tipped, 0.f, 1.f);
  }
  Eigen::Isometry3f t = Eigen::Isometry3f::Identity();
  t.translate(Eigen::Vector3f(pose.translation.x(), pose.translation.y(), height));
  t.rotate(Eigen::AngleAxisf(pose.rotation, Eigen::Vector3f::UnitZ()));
  t.rotate(Eigen::AngleAxisf(fallPitch, Eigen::Vector3f::UnitY()));
  t.rotate(Eigen::AngleAxisf(fallRoll, Eigen::Vector3f::UnitX()));
  if(swayRoll != 0.f || swayPitch != 0.f)
  {
    t.rotate(Eigen::AngleAxisf(swayPitch, Eigen::Vector3f::UnitY()));
    t.rotate(Eigen::AngleAxisf(swayRoll, Eigen::Vector3f::UnitX()));
  }
  return t;
}

namespace
{
float uniform(std::mt19937& random, float most)
{
  return most > 0.f ? std::uniform_real_distribution<float>(-most, most)(random) : 0.f;
}

float normal(std::mt19937& random, float sigma)
{
  return sigma > 0.f ? std::normal_distribution<float>(0.f, sigma)(random) : 0.f;
}
} // namespace

World::World(const Scene& scene, const RobotDimensions& dimensions)
    : scene_(scene), dimensions_(dimensions), random_(scene.seed), ode(std::make_unique<Ode>())
{
  initializeOde();
  ode->world = dWorldCreate();
  dWorldSetGravity(ode->world, 0, 0, -9.81);
  dWorldSetERP(ode->world, 0.2);
  dWorldSetCFM(ode->world, 1e-5);
  ode->space = dSimpleSpaceCreate(nullptr); // fixed order of pairs: deterministic contacts
  ode->contacts = dJointGroupCreate(0);

  const FieldDimensions& f = scene.field;
  ode->tag(dCreatePlane(ode->space, 0, 0, 1, 0), Material::carpet);
  for(const float side : {-1.f, 1.f})
  {
    const float x = side * goalPostX(f), y = f.goalPostY(), r = f.goalPostRadius;
    const float top = f.goalHeight + 2.f * r, back = x + side * f.goalDepth;
    for(const float yy : {-y, y})
    {
      dGeomID post = ode->tag(dCreateCylinder(ode->space, r, top), Material::goal);
      dGeomSetPosition(post, x, yy, 0.5 * top);
      ode->obstacles.push_back({{x, yy}, {x, yy}, r});
    }
    dGeomID bar = ode->tag(dCreateCylinder(ode->space, r, 2.f * y + 2.f * r), Material::goal);
    dMatrix3 rotation;
    dRFromAxisAndAngle(rotation, 1, 0, 0, 0.5 * pi);
    dGeomSetRotation(bar, rotation);
    dGeomSetPosition(bar, x, 0, f.goalHeight + r);
    // The net: back and sides as thin boxes, reaching up to the crossbar.
    const float t = 0.02f, h = f.goalHeight + r, depth = f.goalDepth;
    dGeomID backNet = ode->tag(dCreateBox(ode->space, t, 2.f * y, h), Material::net);
    dGeomSetPosition(backNet, back + side * 0.5f * t, 0, 0.5 * h);
    ode->obstacles.push_back({{back, -y}, {back, y}, 0.5f * t});
    for(const float yy : {-y, y})
    {
      dGeomID sideNet = ode->tag(dCreateBox(ode->space, depth, t, h), Material::net);
      dGeomSetPosition(sideNet, x + side * 0.5f * depth, yy + (yy > 0 ? 0.5f : -0.5f) * t, 0.5 * h);
      ode->obstacles.push_back({{x + side * r, yy}, {back, yy}, 0.5f * t});
    }
  }

  // Walls: thick static boxes outside their inner faces stop the ball, the faces stop the footprints.
  if(scene.walls)
  {
    const float hx = 0.5f * scene.walls->size.x(), hy = 0.5f * scene.walls->size.y(), h = scene.walls->height;
    const float t = 0.5f; // thick enough that no ball passes through in a step
    const Eigen::Vector2f corners[4] = {{hx, -hy}, {hx, hy}, {-hx, hy}, {-hx, -hy}};
    for(int k = 0; k < 4; ++k)
    {
      const Eigen::Vector2f a = corners[k], b = corners[(k + 1) % 4];
      const Eigen::Vector2f outwards = Eigen::Vector2f(b.y() - a.y(), a.x() - b.x()).normalized();
      const Eigen::Vector2f centre = 0.5f * (a + b) + 0.5f * t * outwards;
      const Eigen::Vector2f extent = (b - a).cwiseAbs() + Eigen::Vector2f::Constant(2.f * t) - t * outwards.cwiseAbs();
      dGeomID wall = ode->tag(dCreateBox(ode->space, extent.x(), extent.y(), h), Material::wall);
      dGeomSetPosition(wall, centre.x(), centre.y(), 0.5 * h);
      ode->obstacles.push_back({a, b, 0.f});
    }
  }

  // The ball: a hollow sphere (I = 2/3 m r^2). ODE's rolling friction limits the rolling
  // torque to rho * N, which decelerates a rolling ball by rho g / (r (1 + I / (m r^2))).
  const float r = f.ballRadius, m = scene.ballMass, inertia = 2.f / 3.f * m * r * r;
  ode->ballRho = scene.ballDeceleration * r * (1.f + inertia / (m * r * r)) / 9.81f;
  ode->ball = dBodyCreate(ode->world);
  dMass mass;
  dMassSetParameters(&mass, m, 0, 0, 0, inertia, inertia, inertia, 0, 0, 0);
  dBodySetMass(ode->ball, &mass);
  dBodySetAutoDisableFlag(ode->ball, 0);
  ode->ballGeom = ode->tag(dCreateSphere(nullptr, r), Material::ball);
  dGeomSetBody(ode->ballGeom, ode->ball);
  setBall(scene.ball);

  for(const SceneRobot& s : scene.robots)
  {
    SimulatedNao robot;
    robot.team = s.team;
    robot.number = s.number;
    robot.pose = s.pose;
    robot.headYaw = robot.command.headYaw = s.headYaw;
    robot.headPitch = robot.command.headPitch = s.headPitch;
    const NoiseModel& n = scene.noise;
    RobotNoise noise;
    noise.sway = robotRandom(scene.seed, s.team, s.number, NoiseSource::sway);
    noise.inertial = robotRandom(scene.seed, s.team, s.number, NoiseSource::inertial);
    noise.headJoints = robotRandom(scene.seed, s.team, s.number, NoiseSource::headJoints);
    if(n.enabled)
    {
      std::mt19937 mount = robotRandom(scene.seed, s.team, s.number, NoiseSource::cameraMount);
      for(CameraCorrection* c : {&robot.mount.upperCamera, &robot.mount.lowerCamera})
      {
        c->tilt = uniform(mount, n.cameraMount.tilt);
        c->roll = uniform(mount, n.cameraMount.roll);
        c->pan = uniform(mount, n.cameraMount.pan);
      }
      noise.bias.x() = uniform(noise.inertial, n.inertial.bias);
      noise.bias.y() = uniform(noise.inertial, n.inertial.bias);
    }
    robots_.push_back(robot);
    speedBias_.push_back(Eigen::Vector3f::Zero());
    noise_.push_back(std::move(noise));

    dBodyID body = dBodyCreate(ode->world);
    dBodySetKinematic(body);
    std::vector<dGeomID> geoms;
    const float hip = scene.walk.standHipHeight, neck = dimensions.hipToNeckLength;
    auto attach = [&](dGeomID g, float x, float y, float z)
    {
      ode->tag(g, Material::robot, static_cast<int>(robots_.size()) - 1);
      dGeomSetBody(g, body);
      dGeomSetOffsetPosition(g, x, y, z);
      geoms.push_back(g);
    };
    attach(dCreateBox(nullptr, 0.11, 0.16, neck), 0.0, 0.0, 0.5 * neck - 0.02);       // torso
    attach(dCreateSphere(nullptr, 0.065), 0.0, 0.0, neck + 0.065);                   // head
    for(const float side : {-1.f, 1.f})
      attach(dCreateBox(nullptr, 0.16, 0.085, hip), 0.02, side * dimensions.yHipOffset, -0.5 * hip); // leg and foot
    ode->robotBodies.push_back(body);
    ode->robotGeoms.push_back(geoms);
    ode->touching.emplace_back();
    ode->ballDepth.push_back(-1.f);
  }
  for(std::size_t i = 0; i < robots_.size(); ++i)
  {
    placeRobot(static_cast<int>(i), robots_[i].pose);
    sense(robots_[i], i);
  }
}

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
  return sigma > 0.f ? std::normal_distribution<float>(0.f, sigma)(random_) : 0.f;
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
  noise_[static_cast<std::size_t>(index)].envelope = 0.f;
  robot.kickTime = -1.0;
  const Eigen::Isometry3f t = torsoPose(index);
  dBodyID body = ode->robotBodies[static_cast<std::size_t>(index)];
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
    state.robots.push_back({robots_[i].team, robots_[i].number, torsoPose(static_cast<int>(i)), robots_[i].headYaw,
                            robots_[i].headPitch});
  const BallState b = ball();
  state.ballPosition = b.position;
  state.ballOrientation = b.orientation;
  return state;
}

void World::fall(SimulatedNao& robot, const Eigen::Vector2f& pushDirection)
{
  // It falls the way it is pushed: mostly backwards when it ran into something ahead.
  const Eigen::Vector2f local = Eigen::Rotation2Df(-robot.pose.rotation) * pushDirection;
  robot.posture = NaoPosture::lying;
  robot.postureTime = 0.0;
  robot.kickTime = -1.0;
  robot.walkedSpeed = Pose2f();
  robot.falls++;
  if(std::abs(local.x()) >= std::abs(local.y()))
  {
    robot.fallPitch = local.x() > 0.f ? 0.5f * pi : -0.5f * pi;
    robot.fallRoll = 0.f;
  }
  else
  {
    robot.fallPitch = 0.f;
    robot.fallRoll = local.y() > 0.f ? -0.5f * pi : 0.5f * pi;
  }
}

void World::stepRobot(SimulatedNao& robot, std::size_t index)
{
  const float dt = static_cast<float>(stepSize);
  const WalkModel& walk = scene_.walk;

  // Head: towards the clipped targets at the requested speed, at most the joints' speed.
  const float yawTarget = std::clamp(robot.command.headYaw, NaoHeadLimits::minYaw, NaoHeadLimits::maxYaw);
  const float pitchTarget = std::clamp(robot.command.headPitch, NaoHeadLimits::minPitch, NaoHeadLimits::maxPitch);
  const float yawStep = std::min(std::abs(robot.command.headSpeed), NaoHeadLimits::maxYawSpeed) * dt;
  const float pitchStep = std::min(std::abs(robot.command.headSpeed), NaoHeadLimits::maxPitchSpeed) * dt;
  robot.headYaw += std::clamp(yawTarget - robot.headYaw, -yawStep, yawStep);
  robot.headPitch += std::clamp(pitchTarget - robot.headPitch, -pitchStep, pitchStep);

  if(robot.posture != NaoPosture::upright)
  {
    robot.postureTime += dt;
    const FallModel& f = scene_.fall;
    if(robot.posture == NaoPosture::lying)
    {
      const float target = robot.fallPitch != 0.f ? std::copysign(0.5f * pi, robot.fallPitch) : 0.f;
      const float targetRoll = robot.fallRoll != 0.f ? std::copysign(0.5f * pi, robot.fallRoll) : 0.f;
      const float progress = std::min(1.f, static_cast<float>(robot.postureTime) / fallDuration);
      // Animate the fall from the start angles recorded by fall(): they are +-pi/2 there, scale them in.
      robot.fallPitch = target * std::max(progress, 1e-3f);
      robot.fallRoll = targetRoll * std::max(progress, 1e-3f);
      if(robot.postureTime >= f.lyingTime)
      {
        robot.posture = NaoPosture::standingUp;
        robot.postureTime = 0.0;
      }
    }
    else
    {
      const float remaining = std::max(0.f, 1.f - static_cast<float>(robot.postureTime) / f.standUpTime);
      robot.fallPitch = robot.fallPitch == 0.f ? 0.f : std::copysign(0.5f * pi * remaining, robot.fallPitch);
      robot.fallRoll = robot.fallRoll == 0.f ? 0.f : std::copysign(0.5f * pi * remaining, robot.fallRoll);
      if(remaining <= 0.f)
      {
        robot.posture = NaoPosture::upright;
        robot.fallPitch = robot.fallRoll = 0.f;
        robot.pose.rotation = normalizeAngle(robot.pose.rotation + gaussian(f.headingNoise));
      }
    }
    return;
  }

  // Kick: the robot stands while its leg swings; the ball is hit half-way if it is in reach.
  if(robot.kickTime < 0.0 && robot.command.kick)
    robot.kickTime = 0.0;
  Pose2f target = robot.command.walkSpeed;
  if(robot.kickTime >= 0.0)
  {
    const double before = robot.kickTime;
    robot.kickTime += dt;
    target = Pose2f();
    const KickModel& k = scene_.kick;
    if(before < 0.5 * k.duration && robot.kickTime >= 0.5 * k.duration)
    {
      const BallState b = ball();
      const Eigen::Vector2f local = robot.pose.inverse() * b.position.head<2>();
      if(local.x() > 0.f && local.x() < k.reach && std::abs(local.y()) < 0.15f && b.position.z() < 0.2f)
      {
        const float direction = robot.pose.rotation + gaussian(k.directionNoise);
        const float speed = k.speed * std::max(0.f, 1.f + gaussian(k.speedNoise));
        setBall(b.position.head<2>(), speed * Eigen::Vector2f(std::cos(direction), std::sin(direction)));
        kicker_ = static_cast<int>(index); // a later kick in the same step sets the ball again: it wins
      }
    }
    if(robot.kickTime >= k.duration)
      robot.kickTime = -1.0;
  }

  // Walk: requested speed within the NAO's limits, reached with limited acceleration.
  target.translation.x() = std::clamp(target.translation.x(), -walk.maxBackward, walk.maxForward);
  target.translation.y() = std::clamp(target.translation.y(), -walk.maxSideways, walk.maxSideways);
  target.rotation = std::clamp(target.rotation, -walk.maxTurn, walk.maxTurn);
  const float dv = walk.acceleration * dt, dw = walk.turnAcceleration * dt;
  Pose2f& v = robot.walkedSpeed;
  v.translation += (target.translation - v.translation).cwiseMax(-dv).cwiseMin(dv);
  v.rotation += std::clamp(target.rotation - v.rotation, -dw, dw);

  // Truth deviates from what the walk intends by a slowly varying relative error
  // (Ornstein-Uhlenbeck, std dev speedNoise); odometry reports the intent with white noise.
  Eigen::Vector3f& bias = speedBias_[index];
  const float decay = std::exp(-dt / std::max(walk.noiseTime, dt));
  const float drive = walk.speedNoise * std::sqrt(1.f - decay * decay);
  for(int i = 0; i < 3; ++i)
    bias[i] = decay * bias[i] + gaussian(drive);
  const Pose2f truth(v.rotation * (1.f + bias[2]) * dt, v.translation.x() * (1.f + bias[0]) * dt,
                     v.translation.y() * (1.f + bias[1]) * dt);
  const float n = walk.odometryNoise;
  const Pose2f reported(v.rotation * (1.f + gaussian(n)) * dt, v.translation.x() * (1.f + gaussian(n)) * dt,
                        v.translation.y() * (1.f + gaussian(n)) * dt);
  robot.pose = robot.pose * truth;
  robot.odometry = robot.odometry * reported;
}

void World::sway(SimulatedNao& robot, std::size_t index)
{
  const SwayModel& model = scene_.noise.sway;
  RobotNoise& noise = noise_[index];
  const float dt = static_cast<float>(stepSize);
  const Pose2f& v = robot.walkedSpeed;
  const bool walking = robot.posture == NaoPosture::upright && robot.kickTime < 0.0 &&
                       (v.translation.squaredNorm() > 1e-8f || std::abs(v.rotation) > 1e-4f);
  noise.envelope = robot.posture != NaoPosture::upright || !scene_.noise.enabled
                       ? 0.f
                       : std::clamp(noise.envelope + (walking ? dt : -dt) / model.stepDuration, 0.f, 1.f);
  if(noise.envelope == 0.f)
  {
    robot.swayRoll = robot.swayPitch = 0.f;
    robot.stepPhase = 0.0;
    return;
  }
  const double before = robot.stepPhase;
  robot.stepPhase += dt / model.stepDuration;
  if(std::floor(robot.stepPhase) != std::floor(before))
  {
    noise.rollScale = 1.f + uniform(noise.sway, model.variation);
    noise.pitchScale = 1.f + uniform(noise.sway, model.variation);
  }
  // Both are zero at each step's start, so a step's new amplitude joins on smoothly.
  const float phase = static_cast<float>(robot.stepPhase - std::floor(robot.stepPhase / 2.0) * 2.0);
  robot.swayRoll = noise.envelope * noise.rollScale * model.roll * std::sin(pi * phase);
  robot.swayPitch = noise.envelope * noise.pitchScale * model.pitch * std::sin(2.f * pi * phase);
}

void World::sense(SimulatedNao& robot, std::size_t index)
{
  // The torso's tilt against gravity, read off its rotation in the robot frame (inverse of Ry(pitch) * Rx(roll)).
  const Eigen::Matrix3f r = torsoInRobot(static_cast<int>(index)).rotation();
  const Eigen::Vector2f truth(std::atan2(-r(1, 2), std::hypot(r(0, 2), r(2, 2))), std::atan2(r(0, 2), r(2, 2)));
  const NoiseModel& model = scene_.noise;
  Eigen::Vector2f reading = truth;
  float yaw = 0.f, pitch = 0.f;
  if(model.enabled)
  {
    RobotNoise& noise = noise_[index];
    noise.history.push_front(truth);
    const std::size_t lag = static_cast<std::size_t>(std::lround(model.inertial.lag / stepSize));
    while(noise.history.size() > lag + 1)
      noise.history.pop_back();
    reading = noise.history.back() + noise.bias;
    reading.x() += normal(noise.inertial, model.inertial.noise);
    reading.y() += normal(noise.inertial, model.inertial.noise);
    yaw = normal(noise.headJoints, model.headJoints);
    pitch = normal(noise.headJoints, model.headJoints);
  }
  robot.inertialRoll = reading.x();
  robot.inertialPitch = reading.y();
  robot.headYawNoise = yaw;
  robot.headPitchNoise = pitch;
}

void World::resolveCollisions(std::vector<Pose2f>& previous)
{
  const float dt = static_cast<float>(stepSize);
  const std::size_t count = robots_.size();
  std::vector<std::set<int>> touching(count);
  std::vector<float> hardest(count, 0.f);
  std::vector<Eigen::Vector2f> hardestDirection(count, Eigen::Vector2f::Zero());
  auto velocity = [&](std::size_t i) { return Eigen::Vector2f((robots_[i].pose.translation - previous[i].translation) / dt); };
  auto note = [&](std::size_t i, int what, const Eigen::Vector2f& normal, float approach) {
    touching[i].insert(what);
    if(!ode->touching[i].count(what) && approach > hardest[i])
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
    ode->touching[i] = std::move(touching[i]);
  }
}

void World::noteBallTouches()
{
  ballTouches_.clear();
  ballToucher_ = kicker_;
  float deepest = -1.f;
  for(std::size_t i = 0; i < robots_.size(); ++i)
  {
    const float depth = ode->ballDepth[i];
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
    dBodySetLinearVel(ode->robotBodies[i], v.x(), v.y(), v.z());
    dBodySetAngularVel(ode->robotBodies[i], w.x(), w.y(), w.z());
  }
  std::fill(ode->ballDepth.begin(), ode->ballDepth.end(), -1.f);
  dSpaceCollide2(ode->ballGeom, reinterpret_cast<dGeomID>(ode->space), ode.get(), &Ode::nearCallback);
  for(const auto& geoms : ode->robotGeoms)
    for(dGeomID g : geoms)
      Ode::nearCallback(ode.get(), ode->ballGeom, g);
  noteBallTouches();
  dWorldStep(ode->world, dt);
  dJointGroupEmpty(ode->contacts);
  settleBall();
  for(std::size_t i = 0; i < count; ++i)
  {
    // Put the bodies exactly where the walk model says, not where ODE's integration left them.
    const Eigen::Isometry3f t = bodyPose(i);
    dBodySetPosition(ode->robotBodies[i], t.translation().x(), t.translation().y(), t.translation().z());
    const Eigen::Quaternionf q(t.rotation());
    const dReal wxyz[4] = {q.w(), q.x(), q.y(), q.z()};
    dBodySetQuaternion(ode->robotBodies[i], wxyz);
  }
  time_ += dt;
  ++steps_;
}
} // namespace tessera
