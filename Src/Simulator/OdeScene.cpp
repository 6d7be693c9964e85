#include "Simulator/OdeScene.h"

#include <algorithm>
#include <cmath>
#include <iterator>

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

/** How the ball meets a material: Coulomb friction, restitution, and the speed below which it does not bounce. */
struct Surface
{
  dReal friction, bounce, bounceSpeed;
};

/** Indexed by Material. */
constexpr Surface surfaces[] = {
    {1.0, 0.1, 0.2},  // carpet
    {0.2, 0.6, 0.05}, // goal
    {0.8, 0.05, 0.5}, // net
    {0.3, 0.5, 0.05}, // wall
    {0.3, 0.3, 0.05}, // robot
    {0.3, 0.3, 0.05}, // ball
};
static_assert(std::size(surfaces) == static_cast<std::size_t>(Material::ball) + 1);
} // namespace

OdeScene::OdeScene()
{
  initializeOde();
  world = dWorldCreate();
  dWorldSetGravity(world, 0, 0, -9.81);
  dWorldSetERP(world, 0.2);
  dWorldSetCFM(world, 1e-5);
  space = dSimpleSpaceCreate(nullptr); // fixed order of pairs: deterministic contacts
  contacts = dJointGroupCreate(0);
}

OdeScene::~OdeScene()
{
  for(const RobotBody& body : bodies)
    for(dGeomID g : body.geoms)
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

dGeomID OdeScene::tag(dGeomID geom, Material material, int owner)
{
  dGeomSetData(geom, reinterpret_cast<void*>(materials.size()));
  materials.push_back(material);
  owners.push_back(owner);
  return geom;
}

void OdeScene::collideBall()
{
  for(RobotBody& body : bodies)
    body.ballDepth = -1.f;
  dSpaceCollide2(ballGeom, reinterpret_cast<dGeomID>(space), this, &OdeScene::nearCallback);
  for(const RobotBody& body : bodies)
    for(dGeomID g : body.geoms)
      nearCallback(this, ballGeom, g);
}

void OdeScene::nearCallback(void* data, dGeomID a, dGeomID b)
{
  static_cast<OdeScene*>(data)->contact(a, b);
}

void OdeScene::contact(dGeomID a, dGeomID b)
{
  dContactGeom geoms[4];
  const int n = dCollide(a, b, 4, geoms, sizeof(dContactGeom));
  const dGeomID other = a == ballGeom ? b : a;
  const std::size_t id = reinterpret_cast<std::size_t>(dGeomGetData(other));
  const Material material = materials[id];
  if(owners[id] >= 0)
    for(int i = 0; i < n; ++i)
    {
      float& depth = bodies[static_cast<std::size_t>(owners[id])].ballDepth;
      depth = std::max(depth, static_cast<float>(geoms[i].depth));
    }
  for(int i = 0; i < n; ++i)
  {
    dContact c{};
    c.geom = geoms[i];
    c.surface.mode = dContactBounce | dContactSoftCFM | dContactApprox1;
    c.surface.soft_cfm = 1e-5;
    const Surface& surface = surfaces[static_cast<std::size_t>(material)];
    c.surface.mu = surface.friction;
    c.surface.bounce = surface.bounce;
    c.surface.bounce_vel = surface.bounceSpeed;
    if(material == Material::carpet)
    {
      c.surface.mode |= dContactRolling;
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
    }
    const dJointID joint = dJointCreateContact(world, contacts, &c);
    dJointAttach(joint, dGeomGetBody(c.geom.g1), dGeomGetBody(c.geom.g2));
  }
}
} // namespace tessera
