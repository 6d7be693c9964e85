// A simulated world as `Scenes/*.json` describes it: its location (the folder of
// Config/Locations whose fieldDimensions.json gives the field), the backdrop photo and its
// geometry, walls around the field, light, robots with their start poses, the ball,
// scheduled backdrop changes, light changes, the camera's automatics, spectators, the robots' walk/fall model, how they
// are imperfect (noise), the match rules and the random seed. README.md's simulator section lists the backdrop's keys.
// Global frame = team 1's field frame (team 1 plays towards +x).
#pragma once

#include "Libs/Math/Pose2f.h"
#include "Representations/Configuration/FieldDimensions.h"
#include "Simulator/CameraExposure.h"
#include "Simulator/Lighting.h"
#include "Simulator/MatchRules.h"
#include "Simulator/NoiseModel.h"
#include "Simulator/Spectators.h"

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace tessera
{

/** x of the goal posts' centres: their field-side faces flush with the goal line's field-side edge. */
inline float goalPostX(const FieldDimensions& f)
{
  return f.halfLength() - f.lineWidth + f.goalPostRadius;
}

enum class BackdropShape
{
  sphere,   // equirectangular photo on a sphere: each pixel at its true direction
  cylinder, // the same photo on a vertical cylinder (elevation through tan), so walls stay upright
  box       // a rectangular room: its walls, floor and ceiling are flat photos, each the panorama as seen
            // from its centre through that face (a gnomonic crop, as a cube map's face)
};
TESSERA_ENUM(BackdropShape, {BackdropShape::sphere, "sphere"}, {BackdropShape::cylinder, "cylinder"},
             {BackdropShape::box, "box"})

/**
 * Walls around the field: an axis-parallel rectangle that stops the ball and the robots. Its
 * centre need not be the field's: a real venue's walls stand nearer the field on one side.
 */
struct RoomWalls
{
  Eigen::Vector2f size = Eigen::Vector2f::Zero();   // inner length (along x) and width (along y), m
  Eigen::Vector2f centre = Eigen::Vector2f::Zero(); // of the rectangle, global frame, m
  float height = 0.f;                               // m

  /** The inner faces' corner at -x, -y and the one at +x, +y (global frame, m). */
  Eigen::Vector2f low() const { return centre - 0.5f * size; }
  Eigen::Vector2f high() const { return centre + 0.5f * size; }
};

/** A region of the panorama covered by a crop of another photo from time `from` to `to` (s). */
struct BackdropChange
{
  std::string photo; // name in the backdrop directory, without ".png"
  float from = 0.f;  // seconds since the start
  float to = 0.f;
  float azimuth = 0.f;        // centre of the region, global frame, radians (0: +x, pi/2: +y)
  float width = 0.5f;         // azimuth extent, radians
  float elevationLow = -0.2f; // radians above the horizon of the panorama's centre
  float elevationHigh = 0.3f;
  float sourceAzimuth = 0.f; // where the crop is taken from in `photo`
};

struct BackdropSpec
{
  std::string photo;          // name without ".png"
  std::filesystem::path file; // resolved photo file
  BackdropShape shape = BackdropShape::sphere;
  float radius = 8.f;        // m, around the field centre (sphere, cylinder)
  RoomWalls room;            // box: the room's walls, whose inner faces show the photo
  float centreHeight = 1.2f; // m, the height the photo was taken at (a box: above the room's centre)
  float rotation = 0.f;      // rad: azimuth of the photo's centre column in the global frame
  std::vector<BackdropChange> changes;
  std::vector<std::filesystem::path> changeFiles; // resolved, parallel to changes
};

struct LightSpec
{
  float ambient = 0.55f; // fraction of full brightness on shaded objects
  float diffuse = 0.55f;
  Eigen::Vector3f direction{0.3f, 0.2f, -1.f}; // towards which the light shines
  LightSchedule schedule;                      // the lamps' colour temperature and changes over time (Lighting.h)
};

struct SceneRobot
{
  int team = 1;   // 1 or 2
  int number = 1; // 1..6 (jersey)
  Pose2f pose;    // global frame
  float headYaw = 0.f;
  float headPitch = 0.f;
};

struct WalkModel
{
  float maxForward = 0.25f;      // m/s
  float maxBackward = 0.1f;      // m/s
  float maxSideways = 0.15f;     // m/s
  float maxTurn = 1.0f;          // rad/s
  float acceleration = 0.5f;     // m/s^2, towards the requested speed
  float turnAcceleration = 3.f;  // rad/s^2
  float speedNoise = 0.05f;      // relative std dev of the true speed around the walked one (slowly varying)
  float noiseTime = 1.0f;        // s, correlation time of that deviation
  float odometryNoise = 0.02f;   // relative std dev per step of the reported motion
  float standHipHeight = 0.235f; // m, hip centre above the ground while walking

  void validate() const; // speeds, accelerations and noises >= 0, the hip height > 0
};

struct FallModel
{
  float fallSpeed = 0.15f;      // m/s approach speed in a collision above which a fall can happen
  float fallProbability = 0.7f; // per such collision
  float lyingTime = 3.f;        // s on the ground
  float standUpTime = 2.f;      // s to get up
  float headingNoise = 0.4f;    // rad, std dev of the heading change when it is up again

  void validate() const; // times and noises >= 0, a probability in [0, 1]
};

struct KickModel
{
  float speed = 2.5f;           // m/s given to the ball
  float directionNoise = 0.08f; // rad
  float speedNoise = 0.1f;      // relative
  float reach = 0.28f;          // m from the hip centre forward within which the ball is hit
  float duration = 0.8f;        // s the kick takes; the ball is hit half-way

  void validate() const; // all >= 0, the reach > 0
};

struct Scene
{
  std::string name;
  std::filesystem::path file;
  std::string location = "Default"; // Config/Locations/<location>: the field, and the robots' location by default
  FieldDimensions field;            // the location's
  BackdropSpec backdrop;
  std::optional<RoomWalls> walls; // a box backdrop's room, or plain walls around a sphere or cylinder
  LightSpec light;
  std::vector<SceneRobot> robots;
  Eigen::Vector2f ball = Eigen::Vector2f::Zero();
  float ballMass = 0.055f;       // kg
  float ballDeceleration = 0.7f; // m/s^2 of a ball rolling freely on the carpet (rolling friction)
  WalkModel walk;
  FallModel fall;
  KickModel kick;
  NoiseModel noise;        // sway, sensor errors, camera mount errors, image noise
  CameraAutomatics camera; // the NAO camera's auto exposure and white balance (on unless the scene turns them off)
  PeopleSpec people;       // spectators around the field (none unless the scene has them)
  MatchRules match;        // how the referee runs a match in this scene
  std::uint32_t seed = 1;
};

/**
 * Loads a scene. A bad value or an unknown key throws ConfigError naming the file and key;
 * a missing backdrop photo throws one that says to run Make/setup.sh. Photos are looked up
 * in `backdropDirectory`, or, when it is empty, in `<scene's folder>/../Assets/Backdrops`;
 * the location's field in `configRoot` (as Config searches it for that location), or, when
 * it is empty, in `<scene's folder>/../Config`.
 */
Scene loadScene(const std::filesystem::path& file, const std::filesystem::path& backdropDirectory = {},
                const std::filesystem::path& configRoot = {});
} // namespace tessera
