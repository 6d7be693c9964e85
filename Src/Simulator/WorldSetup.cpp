// Building a world from its scene: the ODE scene (carpet, goals, walls, ball, the robots'
// bodies, in that order: ODE's results depend on it) and each robot's start state and noise.
#include "Simulator/OdeScene.h"
#include "Simulator/World.h"

#include "Libs/Math/Angle.h"

namespace tessera
{
namespace
{
void addCarpetAndGoals(OdeScene& ode, const FieldDimensions& f)
{
  ode.tag(dCreatePlane(ode.space, 0, 0, 1, 0), Material::carpet);
  for(const float side : {-1.f, 1.f})
  {
    const float x = side * goalPostX(f), y = f.goalPostY(), r = f.goalPostRadius;
    const float top = f.goalHeight + 2.f * r, back = x + side * f.goalDepth;
    for(const float yy : {-y, y})
    {
      dGeomID post = ode.tag(dCreateCylinder(ode.space, r, top), Material::goal);
      dGeomSetPosition(post, x, yy, 0.5 * top);
      ode.obstacles.push_back({{x, yy}, {x, yy}, r});
    }
    dGeomID bar = ode.tag(dCreateCylinder(ode.space, r, 2.f * y + 2.f * r), Material::goal);
    dMatrix3 rotation;
    dRFromAxisAndAngle(rotation, 1, 0, 0, 0.5 * pi);
    dGeomSetRotation(bar, rotation);
    dGeomSetPosition(bar, x, 0, f.goalHeight + r);
    // The net: back and sides as thin boxes, reaching up to the crossbar.
    const float t = 0.02f, h = f.goalHeight + r, depth = f.goalDepth;
    dGeomID backNet = ode.tag(dCreateBox(ode.space, t, 2.f * y, h), Material::net);
    dGeomSetPosition(backNet, back + side * 0.5f * t, 0, 0.5 * h);
    ode.obstacles.push_back({{back, -y}, {back, y}, 0.5f * t});
    for(const float yy : {-y, y})
    {
      dGeomID sideNet = ode.tag(dCreateBox(ode.space, depth, t, h), Material::net);
      dGeomSetPosition(sideNet, x + side * 0.5f * depth, yy + (yy > 0 ? 0.5f : -0.5f) * t, 0.5 * h);
      ode.obstacles.push_back({{x + side * r, yy}, {back, yy}, 0.5f * t});
    }
  }
}

/** Thick static boxes outside the walls' inner faces stop the ball, the faces stop the footprints. */
void addWalls(OdeScene& ode, const RoomWalls& walls)
{
  const Eigen::Vector2f low = walls.low(), high = walls.high();
  const float h = walls.height;
  const float t = 0.5f; // thick enough that no ball passes through in a step
  const Eigen::Vector2f corners[4] = {{high.x(), low.y()}, high, {low.x(), high.y()}, low};
  for(int k = 0; k < 4; ++k)
  {
    const Eigen::Vector2f a = corners[k], b = corners[(k + 1) % 4];
    const Eigen::Vector2f outwards = Eigen::Vector2f(b.y() - a.y(), a.x() - b.x()).normalized();
    const Eigen::Vector2f centre = 0.5f * (a + b) + 0.5f * t * outwards;
    const Eigen::Vector2f extent = (b - a).cwiseAbs() + Eigen::Vector2f::Constant(2.f * t) - t * outwards.cwiseAbs();
    dGeomID wall = ode.tag(dCreateBox(ode.space, extent.x(), extent.y(), h), Material::wall);
    dGeomSetPosition(wall, centre.x(), centre.y(), 0.5 * h);
    ode.obstacles.push_back({a, b, 0.f});
  }
}

/**
 * The ball: a hollow sphere (I = 2/3 m r^2). ODE's rolling friction limits the rolling
 * torque to rho * N, which decelerates a rolling ball by rho g / (r (1 + I / (m r^2))).
 */
void addBall(OdeScene& ode, const Scene& scene)
{
  const float r = scene.field.ballRadius, m = scene.ballMass, inertia = 2.f / 3.f * m * r * r;
  ode.ballRho = scene.ballDeceleration * r * (1.f + inertia / (m * r * r)) / 9.81f;
  ode.ball = dBodyCreate(ode.world);
  dMass mass;
  dMassSetParameters(&mass, m, 0, 0, 0, inertia, inertia, inertia, 0, 0, 0);
  dBodySetMass(ode.ball, &mass);
  dBodySetAutoDisableFlag(ode.ball, 0);
  ode.ballGeom = ode.tag(dCreateSphere(nullptr, r), Material::ball);
  dGeomSetBody(ode.ballGeom, ode.ball);
}

/** A robot's noise generators, and the errors it keeps for the whole match drawn from them: its cameras' mount
    (into `mount`) and its inertial unit's bias. */
RobotNoise robotNoise(const Scene& scene, const SceneRobot& s, CameraCalibration& mount)
{
  const NoiseModel& n = scene.noise;
  RobotNoise noise;
  noise.sway = robotRandom(scene.seed, s.team, s.number, NoiseSource::sway);
  noise.inertial = robotRandom(scene.seed, s.team, s.number, NoiseSource::inertial);
  noise.headJoints = robotRandom(scene.seed, s.team, s.number, NoiseSource::headJoints);
  if(n.enabled)
  {
    std::mt19937 mountRandom = robotRandom(scene.seed, s.team, s.number, NoiseSource::cameraMount);
    for(CameraCorrection* c : {&mount.upperCamera, &mount.lowerCamera})
    {
      c->tilt = uniformWithin(mountRandom, n.cameraMount.tilt);
      c->roll = uniformWithin(mountRandom, n.cameraMount.roll);
      c->pan = uniformWithin(mountRandom, n.cameraMount.pan);
    }
    noise.bias.x() = uniformWithin(noise.inertial, n.inertial.bias);
    noise.bias.y() = uniformWithin(noise.inertial, n.inertial.bias);
  }
  return noise;
}

/** A NAO's kinematic body: torso, head and legs as boxes and a sphere, as they stand. */
void addRobotBody(OdeScene& ode, RobotNoise noise, float standHipHeight, const RobotDimensions& dimensions)
{
  RobotBody robot;
  robot.noise = std::move(noise);
  robot.body = dBodyCreate(ode.world);
  dBodySetKinematic(robot.body);
  const int owner = static_cast<int>(ode.bodies.size());
  const float hip = standHipHeight, neck = dimensions.hipToNeckLength;
  auto attach = [&](dGeomID g, float x, float y, float z)
  {
    ode.tag(g, Material::robot, owner);
    dGeomSetBody(g, robot.body);
    dGeomSetOffsetPosition(g, x, y, z);
    robot.geoms.push_back(g);
  };
  attach(dCreateBox(nullptr, 0.11, 0.16, neck), 0.0, 0.0, 0.5 * neck - 0.02); // torso
  attach(dCreateSphere(nullptr, 0.065), 0.0, 0.0, neck + 0.065);              // head
  for(const float side : {-1.f, 1.f})
    attach(dCreateBox(nullptr, 0.16, 0.085, hip), 0.02, side * dimensions.yHipOffset, -0.5 * hip); // leg and foot
  ode.bodies.push_back(std::move(robot));
}
} // namespace

World::World(const Scene& scene, const RobotDimensions& dimensions)
    : scene_(scene), dimensions_(dimensions), random_(scene.seed), spectators_(scene.people, scene.field, scene.seed),
      ode(std::make_unique<OdeScene>())
{
  addCarpetAndGoals(*ode, scene.field);
  if(scene.walls)
    addWalls(*ode, *scene.walls);
  addBall(*ode, scene);
  setBall(scene.ball);

  for(const SceneRobot& s : scene.robots)
  {
    SimulatedNao robot;
    robot.team = s.team;
    robot.number = s.number;
    robot.pose = s.pose;
    robot.headYaw = robot.command.headYaw = s.headYaw;
    robot.headPitch = robot.command.headPitch = s.headPitch;
    RobotNoise noise = robotNoise(scene, s, robot.mount);
    robots_.push_back(robot);
    addRobotBody(*ode, std::move(noise), scene.walk.standHipHeight, dimensions);
  }
  for(std::size_t i = 0; i < robots_.size(); ++i)
  {
    placeRobot(static_cast<int>(i), robots_[i].pose);
    sense(robots_[i], i);
  }
}
} // namespace tessera
