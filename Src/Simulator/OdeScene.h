// The world's ODE side: ODE's world, the space of static shapes (carpet, goals, nets,
// walls), the ball's body, the robots' bodies, and the contacts of a step with the surface
// each material gives them. Internal to the world (World.h): WorldSetup.cpp builds it from a
// scene, World.cpp steps it. ODE's results depend on the order in which bodies and shapes
// are made, so that order is part of the set-up.
#pragma once

#include "Simulator/RobotBody.h"

#include <Eigen/Core>
#include <ode/ode.h>

#include <vector>

namespace tessera
{
enum class Material
{
  carpet,
  goal,
  net,
  wall,
  robot,
  ball
};

/** A static obstacle for the robots' footprints: a vertical post or a wall segment (net). */
struct Obstacle
{
  Eigen::Vector2f a, b; // a == b: a post
  float radius = 0.f;
};

struct OdeScene
{
  dWorldID world = nullptr;
  dSpaceID space = nullptr; // static geometry
  dJointGroupID contacts = nullptr;
  dBodyID ball = nullptr;
  dGeomID ballGeom = nullptr;
  float ballRho = 0.f;           // rolling friction coefficient of the ball on the carpet
  std::vector<RobotBody> bodies; // in the order of World::robots()
  std::vector<Obstacle> obstacles;
  std::vector<Material> materials; // indexed by the geom's data
  std::vector<int> owners;         // indexed by the geom's data: the robot a shape belongs to, or -1

  /** An empty ODE world with gravity and a space for the static shapes. */
  OdeScene();
  ~OdeScene();
  OdeScene(const OdeScene&) = delete;
  OdeScene& operator=(const OdeScene&) = delete;

  /** Gives `geom` its material and owner (a robot's index, or -1); returns it. */
  dGeomID tag(dGeomID geom, Material material, int owner = -1);
  /** This step's contacts of the ball with everything: joints in `contacts`, robots' ballDepth. */
  void collideBall();

private:
  static void nearCallback(void* data, dGeomID a, dGeomID b);
  void contact(dGeomID a, dGeomID b);
};
} // namespace tessera
