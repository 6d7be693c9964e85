// Spectators: where they are (on the path, behind the goal, gone after leaving) from the seed
// alone, and what the camera sees of them: a rendered figure covers exactly the pixels where
// the pinhole ray through the pixel's centre meets an opaque texel of its upright quad, and
// shows that texel's colour there; every other pixel stays as it was without the person.
#include "Simulator/Spectators.h"
#include "Simulator/SpectatorDrawing.h"
#include "Simulator/SpectatorFigure.h"

#include "Framework/ConfigError.h"
#include "Simulator/Renderer.h"
#include "Simulator/Scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

namespace tessera
{
namespace
{
FieldDimensions labField()
{
  return loadScene(TESSERA_SOURCE_DIR "/Scenes/Lab2012.json").field;
}

/** What the pinhole model says a pixel centre sees of the figure: -1 nothing, else the texel's index. */
int texelSeen(const Eigen::Isometry3f& camera, const CameraInfo& info, float px, float py, const FigureQuad& q,
              const SpectatorFigure& figure)
{
  // Camera frame: x along the optical axis, y left, z up; pixel (cx - fx y / x, cy - fy z / x).
  const Eigen::Vector3f ray =
      camera.linear() * Eigen::Vector3f(1.f, (info.opticalCenter().x() - px) / info.focalLength(),
                                        (info.opticalCenter().y() - py) / info.focalLengthHeight());
  const Eigen::Vector3f origin = camera.translation();
  const Eigen::Vector3f normal = q.right.cross(Eigen::Vector3f::UnitZ());
  const float along = (q.base - origin).dot(normal) / ray.dot(normal);
  if(!(along > 0.f))
    return -1;
  const Eigen::Vector3f hit = origin + along * ray;
  const float s = (hit - q.base).dot(q.right) / q.width + 0.5f, t = 1.f - hit.z() / q.height;
  if(s < 0.f || s >= 1.f || t < 0.f || t >= 1.f)
    return -1;
  const int column = static_cast<int>(s * SpectatorFigure::width), row = static_cast<int>(t * SpectatorFigure::height);
  return figure.opaque(column, row) ? row * SpectatorFigure::width + column : -1;
}
} // namespace

TEST(Spectators, SameSeedSamePeopleOnThePath)
{
  PeopleSpec spec;
  spec.walkers = 5;
  spec.standing = 3;
  const FieldDimensions field = labField();
  const Spectators a(spec, field, 7), b(spec, field, 7), c(spec, field, 8);
  const Eigen::Vector2f path = a.pathHalfSize();
  EXPECT_FLOAT_EQ(path.x(), field.carpetHalfLength() + spec.distance);
  bool differs = false;
  for(double time : {0.0, 3.3, 47.0})
  {
    const std::vector<PersonPose> pa = a.at(time), pb = b.at(time), pc = c.at(time);
    ASSERT_EQ(pa.size(), 8u);
    for(std::size_t i = 0; i < pa.size(); ++i)
    {
      EXPECT_EQ(pa[i].position, pb[i].position);
      differs = differs || pa[i].position != pc[i].position;
      // On the rectangle: one coordinate at the path's half-size, the other within it.
      const Eigen::Vector2f p = pa[i].position.cwiseAbs();
      EXPECT_TRUE(std::abs(p.x() - path.x()) < 1e-4f || std::abs(p.y() - path.y()) < 1e-4f) << p.transpose();
      EXPECT_LE(p.x(), path.x() + 1e-4f);
      EXPECT_LE(p.y(), path.y() + 1e-4f);
      EXPECT_GE(pa[i].height, spec.minHeight);
      EXPECT_LE(pa[i].height, spec.maxHeight + 1e-5f);
    }
  }
  EXPECT_TRUE(differs);
  // A walker moves at walking speed: within 0.8..1.2 x 1.2 m/s along the path (straight stretch of 0.1 s).
  const std::vector<PersonPose> now = a.at(10.0), soon = a.at(10.1);
  for(std::size_t i = 3; i < now.size(); ++i) // the standing come first
  {
    const float moved = (soon[i].position - now[i].position).norm();
    if(moved > 0.f && (now[i].position - soon[i].position).cwiseAbs().minCoeff() < 1e-5f)
    {
      EXPECT_GE(moved, 0.8f * 1.2f * 0.1f - 1e-3f);
      EXPECT_LE(moved, 1.2f * 1.2f * 0.1f + 1e-3f);
    }
  }
}

TEST(Spectators, CrowdGathersBehindTheGoalAndLeaves)
{
  PeopleSpec spec;
  spec.crowds = {{10, -1.f, 20.f, 80.f, 1.5f, 3.f}};
  const FieldDimensions field = labField();
  const Spectators s(spec, field, 3);
  const Eigen::Vector2f path = s.pathHalfSize();
  EXPECT_TRUE(s.at(0.0).empty());
  // Everybody stands between arrive + 10 s (the trickle: a quarter of the 60 s, at most 10 s) and leave - 10 s.
  const std::vector<PersonPose> standing = s.at(50.0);
  ASSERT_EQ(standing.size(), 10u);
  for(const PersonPose& p : standing)
  {
    EXPECT_LE(p.position.x(), -path.x());
    EXPECT_GE(p.position.x(), -path.x() - 1.5f);
    EXPECT_LE(std::abs(p.position.y()), 1.5f);
  }
  // Walking off takes at most (path.y + 1.5) / (0.8 * 1.2) s after leave.
  EXPECT_TRUE(s.at(80.0 + (path.y() + 1.5) / 0.96 + 0.1).empty());
  // A crowd that never leaves is a lasting change.
  spec.crowds[0].leave = -1.f;
  EXPECT_EQ(Spectators(spec, field, 3).at(1e4).size(), 10u);
}

TEST(Spectators, SceneKeysAreCheckedStrictly)
{
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "tessera-spectators-test";
  std::filesystem::create_directories(dir);
  // `extra` goes in front of the scene's keys; a key the scene has already ("light", "camera") replaces its line.
  auto load = [&](const std::string& extra)
  {
    std::ifstream in(TESSERA_SOURCE_DIR "/Scenes/Lab2012.json");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string key = extra.substr(0, extra.find(':'));
    const std::size_t existing = text.find("\n  " + key + ":");
    if(existing != std::string::npos)
      text.erase(existing + 1, text.find('\n', existing + 1) - existing);
    text.insert(text.find('{') + 1, extra);
    const std::filesystem::path file = dir / "Scene.json";
    std::ofstream(file) << text;
    return loadScene(file, TESSERA_SOURCE_DIR "/Assets/Backdrops", TESSERA_SOURCE_DIR "/Config");
  };
  auto error = [&](const std::string& extra)
  {
    try
    {
      load(extra);
    }
    catch(const ConfigError& e)
    {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const Scene scene =
      load(R"("people": {"walkers": 3, "crowds": [{"count": 4, "behind": 1, "arrive": 5, "leave": 9}]},)");
  EXPECT_EQ(scene.people.walkers, 3);
  ASSERT_EQ(scene.people.crowds.size(), 1u);
  EXPECT_EQ(scene.people.crowds[0].count, 4);
  EXPECT_NE(error(R"("people": {"walkrs": 3},)").find("key 'people.walkrs': unknown key (did you mean 'walkers'?)"),
            std::string::npos);
  EXPECT_NE(error(R"("people": {"crowds": [{"behind": 2}]},)").find("people.crowds[0].behind"), std::string::npos);
  EXPECT_NE(error(R"("people": {"distance": 6},)").find("people.distance"), std::string::npos); // beyond the backdrop
  EXPECT_NE(error(R"("camera": {"reactionTme": 1},)").find("key 'camera': unknown key 'reactionTme'"),
            std::string::npos);
  EXPECT_NE(error(R"("light": {"changes": [{"at": 3}]},)").find("light.changes[0]"), std::string::npos);
  EXPECT_NE(error(R"("light": {"changes": [{"at": 3, "from": 2, "brightness": 1.2}]},)").find("light.changes[0].at"),
            std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(Spectators, FigureCoversExactlyThePixelsThePinholeModelSays)
{
  Scene scene = loadScene(TESSERA_SOURCE_DIR "/Scenes/Lab2012.json");
  scene.robots.clear();
  Renderer renderer(scene);
  const CameraInfo info; // upper, 640 x 480
  // A camera 0.5 m above the centre looking along +y (yaw 90 deg, level), the person beyond the side line.
  Eigen::Isometry3f camera = Eigen::Isometry3f::Identity();
  camera.translate(Eigen::Vector3f(0.f, 0.f, 0.5f));
  camera.rotate(Eigen::AngleAxisf(1.5707963f, Eigen::Vector3f::UnitZ()));
  RenderState state;
  state.ballPosition = Eigen::Vector3f(-10.f, 0.f, -5.f); // out of sight
  std::vector<std::uint8_t> without, with;
  renderer.renderCameraRgb(camera, info, state, -1, without);
  const PersonPose person{{0.4f, scene.field.carpetHalfWidth() + 0.6f}, 1.8f, 5};
  state.people = {person};
  renderer.renderCameraRgb(camera, info, state, -1, with);

  const SpectatorFigure figure = makeSpectatorFigure(scene.seed, person.figure);
  const FigureQuad quad = figureQuad(person, camera.translation());
  int covered = 0, ambiguous = 0, wrong = 0;
  for(int y = 0; y < info.height; ++y)
    for(int x = 0; x < info.width; ++x)
    {
      const float px = x + 0.5f, py = y + 0.5f;
      const int seen = texelSeen(camera, info, px, py, quad, figure);
      // A pixel whose centre lies within 0.01 px of a texel's or the quad's edge is left out:
      // there float rounding, not the model, decides.
      bool near = false;
      for(const auto& [dx, dy] : {std::pair{0.01f, 0.f}, {-0.01f, 0.f}, {0.f, 0.01f}, {0.f, -0.01f}})
        near = near || texelSeen(camera, info, px + dx, py + dy, quad, figure) != seen;
      const std::uint8_t* w = &with[(static_cast<std::size_t>(y) * info.width + x) * 3];
      const std::uint8_t* o = &without[(static_cast<std::size_t>(y) * info.width + x) * 3];
      if(near)
      {
        ++ambiguous;
        continue;
      }
      if(seen >= 0)
      {
        ++covered;
        const std::uint8_t* texel = &figure.rgba[static_cast<std::size_t>(seen) * 4];
        wrong += w[0] != texel[0] || w[1] != texel[1] || w[2] != texel[2];
      }
      else
        wrong += w[0] != o[0] || w[1] != o[1] || w[2] != o[2];
    }
  // 1.8 m at 3.3 m distance: about 290 px tall and, where the body is, 30 to 90 px wide.
  EXPECT_GT(covered, 5000);
  EXPECT_LT(ambiguous, covered / 10);
  EXPECT_EQ(wrong, 0) << "of " << covered << " covered pixels (" << ambiguous << " at edges left out)";
}
} // namespace tessera
