#include "Simulator/Scene.h"

#include "Framework/Config.h"
#include "Framework/ConfigError.h"
#include "Framework/Validation.h"
#include "Simulator/SceneReader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace tessera
{
TESSERA_SERIALIZE(WalkModel, maxForward, maxBackward, maxSideways, maxTurn, acceleration, turnAcceleration, speedNoise,
                  noiseTime, odometryNoise, standHipHeight)
TESSERA_SERIALIZE(FallModel, fallSpeed, fallProbability, lyingTime, standUpTime, headingNoise)
TESSERA_SERIALIZE(KickModel, speed, directionNoise, speedNoise, reach, duration)
TESSERA_SERIALIZE(CameraAutomatics, autoExposure, autoWhiteBalance, targetLuma, reactionTime, minExposure, maxExposure,
                  greyChroma, maxColourGain)

void WalkModel::validate() const
{
  checkNonNegative("maxForward", maxForward);
  checkNonNegative("maxBackward", maxBackward);
  checkNonNegative("maxSideways", maxSideways);
  checkNonNegative("maxTurn", maxTurn);
  checkNonNegative("acceleration", acceleration);
  checkNonNegative("turnAcceleration", turnAcceleration);
  checkNonNegative("speedNoise", speedNoise);
  checkNonNegative("noiseTime", noiseTime);
  checkNonNegative("odometryNoise", odometryNoise);
  checkPositive("standHipHeight", standHipHeight);
}

void FallModel::validate() const
{
  checkNonNegative("fallSpeed", fallSpeed);
  checkRange("fallProbability", fallProbability, 0.f, 1.f);
  checkNonNegative("lyingTime", lyingTime);
  checkNonNegative("standUpTime", standUpTime);
  checkNonNegative("headingNoise", headingNoise);
}

void KickModel::validate() const
{
  checkNonNegative("speed", speed);
  checkNonNegative("directionNoise", directionNoise);
  checkNonNegative("speedNoise", speedNoise);
  checkPositive("reach", reach);
  checkNonNegative("duration", duration);
}

namespace
{
using Reader = SceneReader;

std::filesystem::path photoFile(const Reader& r, const std::string& key, const std::string& photo,
                                const std::filesystem::path& directory)
{
  const std::filesystem::path file = directory / (photo + ".png");
  if(!std::filesystem::is_regular_file(file))
    r.fail(key, "backdrop photo '" + photo + "' not found at " + file.string() +
                    "; run Make/setup.sh (it runs Util/fetchBackdrops.sh) to fetch and convert the backdrop photos");
  return file;
}

Eigen::Vector2f vector2(Reader& r, const std::string& key, Eigen::Vector2f fallback)
{
  if(!r.has(key))
    return fallback;
  const nlohmann::json& v = r.raw(key);
  if(!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
    r.fail(key, "expected [x, y] in metres, got " + v.dump());
  const Eigen::Vector2f value(v[0].get<float>(), v[1].get<float>());
  if(!value.allFinite())
    r.fail(key, "expected finite [x, y] in metres, got " + v.dump());
  return value;
}
std::string metres(float value)
{
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", static_cast<double>(value));
  return text;
}

/**
 * A rectangle of walls (keys 'size' [length, width], 'centre' [x, y] and 'height', m) that
 * encloses the carpet with room to spare: robots waiting out a penalty stand 0.35 m beyond the
 * carpet's side line (Referee), their footprints 0.11 m round.
 */
RoomWalls roomWalls(Reader& r, const FieldDimensions& field)
{
  constexpr float margin = 0.5f; // m between the carpet and every wall
  RoomWalls walls;
  if(!r.has("size"))
    r.fail("size", "missing: the inner [length, width] of the walls, m");
  walls.size = vector2(r, "size", walls.size);
  walls.centre = vector2(r, "centre", walls.centre);
  const Eigen::Vector2f carpet(field.carpetHalfLength(), field.carpetHalfWidth());
  const Eigen::Vector2f needed = 2.f * (carpet + Eigen::Vector2f::Constant(margin));
  const std::string rule = "the walls must enclose the carpet (" + metres(2.f * carpet.x()) + " x " +
                           metres(2.f * carpet.y()) + " m, centred on the field) with " + metres(margin) +
                           " m to spare on every side";
  if(!(walls.size.x() >= needed.x() && walls.size.y() >= needed.y()))
    r.fail("size", rule + ": at least " + metres(needed.x()) + " x " + metres(needed.y()) + " m");
  const Eigen::Vector2f low = walls.low(), high = walls.high();
  if(!(high.x() >= carpet.x() + margin && -low.x() >= carpet.x() + margin && high.y() >= carpet.y() + margin &&
       -low.y() >= carpet.y() + margin))
    r.fail("centre", rule + "; with this centre they stand at x " + metres(low.x()) + " .. " + metres(high.x()) +
                         ", y " + metres(low.y()) + " .. " + metres(high.y()) + " m");
  walls.height = r.require<float>("height");
  if(!(walls.height > 0.f))
    r.fail("height", "must be positive");
  return walls;
}

/** "kelvin" and "changes" of the light: each change a step ("at") or a drift ("from", "to"). */
void lightSchedule(Reader& l, LightSchedule& schedule)
{
  schedule.kelvin = l.get<float>("kelvin", schedule.kelvin);
  l.eachElement("changes", "{\"at\" or \"from\"/\"to\", \"brightness\", \"kelvin\"}",
                [&](Reader& change)
                {
                  LightChange value;
                  if(change.has("at"))
                  {
                    if(change.has("from") || change.has("to"))
                      change.fail("at", "a step has 'at'; a drift has 'from' and 'to', not both");
                    value.from = value.to = change.require<float>("at");
                  }
                  else
                  {
                    value.from = change.require<float>("from");
                    value.to = change.require<float>("to");
                  }
                  value.brightness = change.get<float>("brightness", -1.f);
                  value.kelvin = change.get<float>("kelvin", -1.f);
                  if(change.has("brightness") && !(value.brightness > 0.f))
                    change.fail("brightness", "must be positive (relative to the nominal light)");
                  if(change.has("kelvin") && !(value.kelvin > 0.f))
                    change.fail("kelvin", "must be positive");
                  schedule.changes.push_back(value);
                });
}

/** The spectators: counts, the path, and the crowds behind the goals. */
void people(Reader& p, PeopleSpec& spec)
{
  spec.walkers = p.get<int>("walkers", spec.walkers);
  spec.standing = p.get<int>("standing", spec.standing);
  spec.distance = p.get<float>("distance", spec.distance);
  spec.walkSpeed = p.get<float>("walkSpeed", spec.walkSpeed);
  spec.minHeight = p.get<float>("minHeight", spec.minHeight);
  spec.maxHeight = p.get<float>("maxHeight", spec.maxHeight);
  p.eachElement("crowds", "{\"count\", \"behind\", \"arrive\", \"leave\", \"depth\", \"width\"}",
                [&](Reader& c)
                {
                  CrowdSpec crowd;
                  crowd.count = c.get<int>("count", crowd.count);
                  crowd.behind = c.require<float>("behind");
                  crowd.arrive = c.get<float>("arrive", crowd.arrive);
                  crowd.leave = c.get<float>("leave", crowd.leave);
                  crowd.depth = c.get<float>("depth", crowd.depth);
                  crowd.width = c.get<float>("width", crowd.width);
                  spec.crowds.push_back(crowd);
                });
}

/** People walk inside the room's walls and in front of the backdrop. */
void peopleFitTheVenue(const Reader& p, const Scene& scene)
{
  const PeopleSpec& spec = scene.people;
  float deepest = 0.f;
  for(const CrowdSpec& c : spec.crowds)
    deepest = std::max(deepest, c.depth);
  const Eigen::Vector2f path(scene.field.carpetHalfLength() + spec.distance,
                             scene.field.carpetHalfWidth() + spec.distance);
  const Eigen::Vector2f reach = path + Eigen::Vector2f(deepest, 0.f);
  // The people's places are centred on the field, the walls need not be: the nearer wall counts.
  const Eigen::Vector2f room = scene.walls ? scene.walls->high().cwiseMin(-scene.walls->low()) : Eigen::Vector2f();
  if(scene.walls && !(reach.x() + 0.2f < room.x() && reach.y() + 0.2f < room.y()))
    p.fail("distance", "the people's path (" + std::to_string(path.x()) + " x " + std::to_string(path.y()) +
                           " m half-size, crowds up to " + std::to_string(deepest) +
                           " m deeper) must stay 0.2 m inside the walls");
  if(scene.backdrop.shape != BackdropShape::box)
  {
    float far = 0.f;
    for(const CrowdSpec& c : spec.crowds)
      far = std::max(far, Eigen::Vector2f(path.x() + c.depth, 0.5f * c.width).norm());
    far = std::max(far, path.norm());
    if(!(far + 0.5f < scene.backdrop.radius))
      p.fail("distance", "the people stand up to " + std::to_string(far) +
                             " m from the centre: keep them 0.5 m in front of the backdrop (radius " +
                             std::to_string(scene.backdrop.radius) + " m)");
  }
}
} // namespace

Scene loadScene(const std::filesystem::path& file, const std::filesystem::path& backdropDirectory,
                const std::filesystem::path& configRoot)
{
  const std::string origin = file.string();
  const nlohmann::json j = readJsonFile(file);
  Reader r(j, origin, "");
  Scene scene;
  scene.file = file;
  scene.name = r.get<std::string>("name", file.stem().string());
  scene.seed = r.get<std::uint32_t>("seed", 1);

  // The field is the location's: its fieldDimensions.json along the config search path.
  if(r.has("field"))
    r.fail("field",
           "replaced by \"location\": the field's dimensions are those of the location's folder in Config/Locations");
  scene.location = r.get<std::string>("location", scene.location);
  {
    const std::filesystem::path root = configRoot.empty() ? file.parent_path().parent_path() / "Config" : configRoot;
    if(scene.location.empty() || !std::filesystem::is_directory(root / "Locations" / scene.location))
      r.fail("location", "no folder " + (root / "Locations" / scene.location).string() +
                             " (available: " + folderNames(root / "Locations") + ")");
    Config::fromRoot(root, {"Default", scene.location, "Default"}).loadInto("fieldDimensions", scene.field);
  }

  const std::filesystem::path photos =
      backdropDirectory.empty() ? file.parent_path().parent_path() / "Assets" / "Backdrops" : backdropDirectory;
  {
    Reader b = r.child("backdrop");
    BackdropSpec& spec = scene.backdrop;
    spec.photo = b.require<std::string>("photo");
    spec.file = photoFile(b, "photo", spec.photo, photos);
    spec.shape = b.get<BackdropShape>("shape", spec.shape);
    if(spec.shape == BackdropShape::box)
    {
      if(b.has("radius"))
        b.fail("radius", "a box room has no radius: its walls are 'size' [length, width] and 'height' (m)");
      spec.room = roomWalls(b, scene.field);
      scene.walls = spec.room;
    }
    else
    {
      for(const char* key : {"size", "height"})
        if(b.has(key))
          b.fail(key, "only a box backdrop has a size and height (walls around a " + std::string(enumName(spec.shape)) +
                          " backdrop are the scene's 'walls')");
      spec.radius = b.get<float>("radius", spec.radius);
      if(!(spec.radius > scene.field.carpetHalfLength()))
        b.fail("radius", "must be larger than half the carpet's length (" +
                             std::to_string(scene.field.carpetHalfLength()) + " m)");
    }
    spec.centreHeight = b.get<float>("centreHeight", spec.centreHeight);
    if(spec.shape == BackdropShape::box && !(spec.centreHeight > 0.f && spec.centreHeight < spec.room.height))
      b.fail("centreHeight",
             "must lie between the floor and the room's height (" + std::to_string(spec.room.height) + " m)");
    spec.rotation = b.get<float>("rotation", spec.rotation);
    if(b.has("changes"))
    {
      const nlohmann::json& list = b.raw("changes");
      if(!list.is_array())
        b.fail("changes", "expected an array");
      for(std::size_t i = 0; i < list.size(); ++i)
      {
        Reader c(list[i], origin, b.keyPath("changes[" + std::to_string(i) + "]"));
        BackdropChange change;
        change.photo = c.require<std::string>("photo");
        spec.changeFiles.push_back(photoFile(c, "photo", change.photo, photos));
        change.from = c.require<float>("from");
        change.to = c.require<float>("to");
        if(!(change.to > change.from))
          c.fail("to", "must be later than 'from'");
        change.azimuth = c.require<float>("azimuth");
        change.width = c.get<float>("width", change.width);
        change.elevationLow = c.get<float>("elevationLow", change.elevationLow);
        change.elevationHigh = c.get<float>("elevationHigh", change.elevationHigh);
        change.sourceAzimuth = c.get<float>("sourceAzimuth", change.azimuth);
        if(!(change.width > 0.f && change.width < 6.2832f))
          c.fail("width", "expected (0, 2 pi) radians");
        if(!(change.elevationHigh > change.elevationLow))
          c.fail("elevationHigh", "must be above elevationLow");
        c.finish();
        spec.changes.push_back(change);
      }
    }
    b.finish();
  }

  if(r.has("walls"))
  {
    Reader w = r.child("walls");
    if(scene.backdrop.shape == BackdropShape::box)
      w.fail("", "a box backdrop's walls are the room's own (backdrop.size, backdrop.centre, backdrop.height)");
    scene.walls = roomWalls(w, scene.field);
    const Eigen::Vector2f low = scene.walls->low(), high = scene.walls->high();
    const float corner = low.cwiseAbs().cwiseMax(high.cwiseAbs()).norm();
    if(!(corner < scene.backdrop.radius))
      w.fail("size", "the walls' corners (" + std::to_string(corner) +
                         " m from the centre) must stand inside the backdrop's radius (" +
                         std::to_string(scene.backdrop.radius) + " m)");
    w.finish();
  }

  {
    Reader l = r.child("light");
    scene.light.ambient = l.get<float>("ambient", scene.light.ambient);
    scene.light.diffuse = l.get<float>("diffuse", scene.light.diffuse);
    if(l.has("direction"))
    {
      const nlohmann::json& d = l.raw("direction");
      if(!d.is_array() || d.size() != 3 || !d[0].is_number() || !d[1].is_number() || !d[2].is_number())
        l.fail("direction", "expected [x, y, z]");
      scene.light.direction = Eigen::Vector3f(d[0].get<float>(), d[1].get<float>(), d[2].get<float>());
      if(scene.light.direction.norm() < 1e-6f)
        l.fail("direction", "must not be zero");
    }
    lightSchedule(l, scene.light.schedule);
    l.finish();
    scene.light.schedule.validate(origin);
  }

  if(r.has("robots"))
  {
    const nlohmann::json& list = r.raw("robots");
    if(!list.is_array())
      r.fail("robots", "expected an array");
    for(std::size_t i = 0; i < list.size(); ++i)
    {
      Reader rr(list[i], origin, "robots[" + std::to_string(i) + "]");
      SceneRobot robot;
      robot.team = rr.require<int>("team");
      if(robot.team != 1 && robot.team != 2)
        rr.fail("team", "expected 1 or 2");
      robot.number = rr.require<int>("number");
      if(robot.number < 1 || robot.number > 6)
        rr.fail("number", "expected 1..6");
      for(const SceneRobot& other : scene.robots)
        if(other.team == robot.team && other.number == robot.number)
          rr.fail("number",
                  "team " + std::to_string(robot.team) + " already has a robot number " + std::to_string(robot.number));
      robot.pose.translation = vector2(rr, "position", robot.pose.translation);
      robot.pose.rotation = normalizeAngle(rr.get<float>("rotation", 0.f));
      robot.headYaw = rr.get<float>("headYaw", 0.f);
      robot.headPitch = rr.get<float>("headPitch", 0.f);
      rr.finish();
      scene.robots.push_back(robot);
    }
  }

  {
    Reader ball = r.child("ball");
    scene.ball = vector2(ball, "position", scene.ball);
    scene.ballMass = ball.get<float>("mass", scene.field.ballColour == BallColour::orange ? 0.055f : 0.045f);
    if(!(scene.ballMass > 0.f))
      ball.fail("mass", "must be positive");
    scene.ballDeceleration = ball.get<float>("deceleration", scene.ballDeceleration);
    if(!(scene.ballDeceleration >= 0.f))
      ball.fail("deceleration", "must not be negative");
    ball.finish();
  }

  r.into("walk", scene.walk);
  r.into("fall", scene.fall);
  r.into("kick", scene.kick);
  r.into("noise", scene.noise);
  r.into("match", scene.match);
  r.into("camera", scene.camera);
  scene.camera.validate(origin);
  if(r.has("people"))
  {
    Reader p = r.child("people");
    people(p, scene.people);
    p.finish();
    scene.people.validate(origin);
    peopleFitTheVenue(p, scene);
  }
  r.finish();
  return scene;
}
} // namespace tessera
