// Scene loading: the shipped scenes load (their robots with noise); a scene's field is its
// location's; a bad value or key names the file and the key; a missing photo says how to get it.
#include "Simulator/Scene.h"
#include "Framework/Config.h"
#include "Framework/ConfigError.h"

#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/imgcodecs.hpp>

namespace tessera
{
namespace
{
class SceneFile : public ::testing::Test
{
protected:
  void SetUp() override
  {
    dir = std::filesystem::temp_directory_path() /
          ("tessera-scene-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(dir);
    cv::imwrite((dir / "plain.png").string(), cv::Mat(8, 16, CV_8UC3, cv::Scalar(10, 20, 30)));
  }
  void TearDown() override { std::filesystem::remove_all(dir); }

  std::filesystem::path write(const std::string& text)
  {
    const std::filesystem::path file = dir / "scene.json";
    std::ofstream(file) << text;
    return file;
  }

  std::string errorOf(const std::string& text)
  {
    try
    {
      loadScene(write(text), dir, config);
    }
    catch(const ConfigError& e)
    {
      return e.what();
    }
    return "";
  }

  std::filesystem::path dir;
  const std::filesystem::path config = TESSERA_SOURCE_DIR "/Config";
};
} // namespace

TEST(Scene, ShippedScenesLoad)
{
  for(const char* name : {"Lab2012", "Workshop2012", "Hall2024", "LabRoom2012"})
  {
    const Scene scene = loadScene(std::filesystem::path(TESSERA_SOURCE_DIR) / "Scenes" / (std::string(name) + ".json"));
    EXPECT_EQ(scene.name, name);
    EXPECT_FALSE(scene.robots.empty());
    EXPECT_TRUE(std::filesystem::is_regular_file(scene.backdrop.file));
  }
  const Scene lab = loadScene(TESSERA_SOURCE_DIR "/Scenes/Lab2012.json");
  EXPECT_EQ(lab.backdrop.photo, "lab");
  EXPECT_FLOAT_EQ(lab.field.fieldLength, 6.f);
  EXPECT_EQ(lab.field.goalColour, GoalColour::yellow);
  const Scene hall = loadScene(TESSERA_SOURCE_DIR "/Scenes/Hall2024.json");
  EXPECT_FLOAT_EQ(hall.field.fieldLength, 9.f);
  EXPECT_EQ(hall.field.goalColour, GoalColour::white);
  // Their robots are imperfect as real ones are: sway, sensor errors, camera mount errors, image noise.
  EXPECT_TRUE(lab.noise.enabled);
  EXPECT_FLOAT_EQ(lab.noise.sway.stepDuration, 0.25f);
  EXPECT_GT(lab.noise.cameraMount.tilt, 0.f);
  EXPECT_GT(lab.noise.image.luma, 0.f);
  EXPECT_FALSE(hall.walls);
  const Scene room = loadScene(TESSERA_SOURCE_DIR "/Scenes/LabRoom2012.json");
  EXPECT_EQ(room.backdrop.shape, BackdropShape::box);
  ASSERT_TRUE(room.walls);
  EXPECT_FLOAT_EQ(room.walls->size.x(), 9.4f);
  EXPECT_FLOAT_EQ(room.walls->size.y(), 7.4f);
  EXPECT_FLOAT_EQ(room.walls->height, 3.f);
}

TEST_F(SceneFile, PlainWallsAroundASphere)
{
  const Scene scene = loadScene(
      write(R"({"backdrop": {"photo": "plain"}, "walls": {"size": [8.6, 6.6], "height": 0.4}})"), dir, config);
  EXPECT_EQ(scene.backdrop.shape, BackdropShape::sphere);
  ASSERT_TRUE(scene.walls);
  EXPECT_FLOAT_EQ(scene.walls->size.y(), 6.6f);
  EXPECT_FLOAT_EQ(scene.walls->height, 0.4f);
  EXPECT_TRUE(scene.walls->centre.isZero()); // centred on the field unless the scene says otherwise
}

TEST_F(SceneFile, AnOffCentreRoomMustHoldTheCarpetWithRoomToSpare)
{
  // The 2012 carpet is 7.4 x 5.4 m: a room needs its walls 4.2 and 3.2 m (0.5 m beyond it) from the centre.
  const std::string box = R"({"backdrop": {"photo": "plain", "shape": "box", "size": [9.4, 7.4], "height": 3, )";
  const Scene scene = loadScene(write(box + R"("centre": [0.4, -0.3]}})"), dir, config);
  ASSERT_TRUE(scene.walls);
  EXPECT_EQ(scene.walls->centre, Eigen::Vector2f(0.4f, -0.3f));
  EXPECT_EQ(scene.backdrop.room.centre, scene.walls->centre);
  EXPECT_NEAR(scene.walls->high().x(), 5.1f, 1e-5f); // 0.4 + 9.4 / 2
  EXPECT_NEAR(scene.walls->low().x(), -4.3f, 1e-5f);
  EXPECT_NEAR(scene.walls->high().y(), 3.4f, 1e-5f); // -0.3 + 7.4 / 2
  EXPECT_NEAR(scene.walls->low().y(), -4.0f, 1e-5f);

  std::string e = errorOf(box + R"("centre": [0.6, 0]}})"); // the -x wall 4.1 m out: 0.4 m beyond the carpet
  EXPECT_NE(e.find("scene.json"), std::string::npos) << e;
  EXPECT_NE(e.find("key 'backdrop.centre'"), std::string::npos) << e;
  EXPECT_NE(e.find("0.50 m to spare"), std::string::npos) << e;
  EXPECT_NE(e.find("x -4.10 .. 5.30"), std::string::npos) << e;
  e = errorOf(box + R"("centre": [0, -0.6]}})");
  EXPECT_NE(e.find("key 'backdrop.centre'"), std::string::npos) << e;
  e = errorOf(box + R"("centre": [0, 0, 1]}})");
  EXPECT_NE(e.find("key 'backdrop.centre'"), std::string::npos) << e;
  EXPECT_NE(e.find("expected [x, y]"), std::string::npos) << e;
  // Too small even when centred: the size is what is wrong.
  e = errorOf(R"({"backdrop": {"photo": "plain", "shape": "box", "size": [8.2, 7.4], "height": 3}})");
  EXPECT_NE(e.find("key 'backdrop.size'"), std::string::npos) << e;
  EXPECT_NE(e.find("at least 8.40 x 6.40 m"), std::string::npos) << e;
  // Plain walls around a sphere follow the same rule, and their corners must stay inside the sphere.
  e = errorOf(R"({"backdrop": {"photo": "plain"}, "walls": {"size": [8.6, 6.6], "centre": [0, 0.2], "height": 1}})");
  EXPECT_NE(e.find("key 'walls.centre'"), std::string::npos) << e;
  e = errorOf(
      R"({"backdrop": {"photo": "plain", "radius": 8}, "walls": {"size": [12, 7], "centre": [1.5, 0], "height": 1}})");
  EXPECT_NE(e.find("key 'walls.size'"), std::string::npos) << e; // the corner (7.5, 3.5) is 8.28 m out
  EXPECT_NE(e.find("backdrop's radius"), std::string::npos) << e;
  // People walk 0.5 m beyond the carpet, 4.2 m from the centre along x: inside a centred room
  // (walls at 4.7 m), not within 0.2 m of the -x wall of one shifted by 0.4 m (at 4.3 m).
  const std::string people = R"(, "people": {"walkers": 2, "distance": 0.5}})";
  EXPECT_NO_THROW(loadScene(write(box + R"("centre": [0, 0]})" + people), dir, config));
  e = errorOf(box + R"("centre": [0.4, 0]})" + people);
  EXPECT_NE(e.find("key 'people.distance'"), std::string::npos) << e;
  EXPECT_NE(e.find("inside the walls"), std::string::npos) << e;
}

TEST_F(SceneFile, MinimalSceneGetsDefaults)
{
  const Scene scene = loadScene(write(R"({"backdrop": {"photo": "plain"}})"), dir, config);
  EXPECT_EQ(scene.location, "Default");
  EXPECT_FLOAT_EQ(scene.field.fieldLength, 6.f); // Config/Locations/Default/fieldDimensions.json
  EXPECT_FLOAT_EQ(scene.backdrop.radius, 8.f);
  EXPECT_TRUE(scene.robots.empty());
  EXPECT_TRUE(scene.noise.enabled);
  const Scene exact = loadScene(write(R"({"backdrop": {"photo": "plain"}, "noise": {"enabled": false}})"), dir, config);
  EXPECT_FALSE(exact.noise.enabled);
}

TEST_F(SceneFile, FieldIsTheLocations)
{
  // A configuration of its own, with a location whose field is 5 x 3.5 m with white goals.
  const std::filesystem::path root = dir / "Config";
  std::filesystem::create_directories(root / "Locations" / "Tiny");
  std::ofstream(root / "Locations" / "Tiny" / "fieldDimensions.json")
      << R"({"fieldLength": 5, "fieldWidth": 3.5, "goalColour": "white"})";
  const Scene tiny = loadScene(write(R"({"location": "Tiny", "backdrop": {"photo": "plain"}})"), dir, root);
  EXPECT_EQ(tiny.location, "Tiny");
  EXPECT_FLOAT_EQ(tiny.field.fieldLength, 5.f);
  EXPECT_FLOAT_EQ(tiny.field.fieldWidth, 3.5f);
  EXPECT_EQ(tiny.field.goalColour, GoalColour::white);
  EXPECT_FLOAT_EQ(tiny.field.goalInnerWidth, FieldDimensions{}.goalInnerWidth); // not in the file
  // The shipped scenes' fields are what their locations' files say, key by key.
  for(const auto& [scene, file] : {std::pair{"Hall2024", "Hall2024"}, std::pair{"Lab2012", "Default"}})
  {
    const Scene shipped =
        loadScene(std::filesystem::path(TESSERA_SOURCE_DIR) / "Scenes" / (std::string(scene) + ".json"));
    EXPECT_EQ(shipped.location, scene);
    const nlohmann::json field = shipped.field;
    const nlohmann::json given = readJsonFile(std::filesystem::path(TESSERA_SOURCE_DIR) / "Config" / "Locations" /
                                              file / "fieldDimensions.json");
    for(const auto& [key, value] : given.items())
      if(value.is_number())
        EXPECT_NEAR(field.at(key).get<double>(), value.get<double>(), 1e-6) << scene << " " << key;
      else
        EXPECT_EQ(field.at(key), value) << scene << " " << key;
  }

  std::ofstream(root / "Locations" / "Tiny" / "fieldDimensions.json") << R"({"goalColour": "blue"})";
  std::string e;
  try
  {
    loadScene(write(R"({"location": "Tiny", "backdrop": {"photo": "plain"}})"), dir, root);
  }
  catch(const ConfigError& error)
  {
    e = error.what();
  }
  EXPECT_NE(e.find((root / "Locations" / "Tiny" / "fieldDimensions.json").string()), std::string::npos) << e;
  EXPECT_NE(e.find("key 'goalColour'"), std::string::npos) << e;
  EXPECT_NE(e.find(R"(expected one of "yellow", "white", got "blue")"), std::string::npos) << e;
}

TEST_F(SceneFile, ErrorsNameFileAndKey)
{
  const std::string file = (dir / "scene.json").string();
  std::string e = errorOf(R"({"backdrop": {"photo": "plain", "radius": "far"}})");
  EXPECT_NE(e.find(file), std::string::npos) << e;
  EXPECT_NE(e.find("backdrop.radius"), std::string::npos) << e;

  e = errorOf(R"({"backdrop": {"photo": "plain"}, "robots": [{"team": 1, "number": 1}, {"team": 3, "number": 2}]})");
  EXPECT_NE(e.find("robots[1].team"), std::string::npos) << e;

  e = errorOf(R"({"backdrop": {"photo": "plain", "radus": 8}})");
  EXPECT_NE(e.find("backdrop.radus"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'radius'"), std::string::npos) << e;

  e = errorOf(R"({"backdrop": {"photo": "plain"}, "walk": {"maxForward": 0.3, "speedNoize": 1}})");
  EXPECT_NE(e.find("speedNoize"), std::string::npos) << e;

  e = errorOf(R"({"location": "Attic", "backdrop": {"photo": "plain"}})");
  EXPECT_NE(e.find("key 'location'"), std::string::npos) << e;
  EXPECT_NE(e.find("Attic"), std::string::npos) << e;
  EXPECT_NE(e.find("available: "), std::string::npos) << e;
  EXPECT_NE(e.find(", Default, Hall2024, "), std::string::npos) << e; // the folders, sorted

  e = errorOf(R"({"field": {"rules": "spl2012"}, "backdrop": {"photo": "plain"}})");
  EXPECT_NE(e.find("key 'field'"), std::string::npos) << e;
  EXPECT_NE(e.find("location"), std::string::npos) << e;

  e = errorOf(R"({"backdrop": {"photo": "plain"}, "ball": {"position": [1]}})");
  EXPECT_NE(e.find("ball.position"), std::string::npos) << e;

  e = errorOf(R"({"backdrop": {"photo": "plain", "changes": [{"photo": "plain", "from": 5, "to": 2, "azimuth": 0}]}})");
  EXPECT_NE(e.find("backdrop.changes[0].to"), std::string::npos) << e;

  e = errorOf(R"({"backdrop": {"photo": "plain"}, "noise": {"sway": {"rol": 0.03}}})");
  EXPECT_NE(e.find("'noise'"), std::string::npos) << e;
  EXPECT_NE(e.find("sway.rol"), std::string::npos) << e;

  // Degrees given for radians.
  e = errorOf(R"({"backdrop": {"photo": "plain"}, "noise": {"cameraMount": {"tilt": 0.8}}})");
  EXPECT_NE(e.find("noise.cameraMount.tilt"), std::string::npos) << e;

  e = errorOf(R"({"backdrop": {"photo": "plain"}, "noise": {"enabled": "no"}})");
  EXPECT_NE(e.find("noise"), std::string::npos) << e;

  const std::string box = R"("backdrop": {"photo": "plain", "shape": "box", )";
  e = errorOf("{" + box + R"("size": [9.4, 7.4]}})");
  EXPECT_NE(e.find("backdrop.height"), std::string::npos) << e;
  e = errorOf("{" + box + R"("size": [9.4, 7.4], "height": 3, "radius": 8}})");
  EXPECT_NE(e.find("backdrop.radius"), std::string::npos) << e;
  e = errorOf("{" + box + R"("size": [7, 5], "height": 3}})");
  EXPECT_NE(e.find("backdrop.size"), std::string::npos) << e;
  EXPECT_NE(e.find("enclose the carpet"), std::string::npos) << e;
  e = errorOf("{" + box + R"("size": [9.4, 7.4], "height": 3, "centreHeight": 3.5}})");
  EXPECT_NE(e.find("backdrop.centreHeight"), std::string::npos) << e;
  e = errorOf("{" + box + R"("size": [9.4, 7.4], "height": 3}, "walls": {"size": [9, 7], "height": 1}})");
  EXPECT_NE(e.find("key 'walls'"), std::string::npos) << e;
  e = errorOf(R"({"backdrop": {"photo": "plain", "size": [9.4, 7.4]}})");
  EXPECT_NE(e.find("backdrop.size"), std::string::npos) << e;
  e = errorOf(R"({"backdrop": {"photo": "plain"}, "walls": {"size": [8.6, 6.6], "height": "high"}})");
  EXPECT_NE(e.find("walls.height"), std::string::npos) << e;
  e = errorOf(R"({"backdrop": {"photo": "plain"}, "walls": {"size": [14, 10], "height": 1}})");
  EXPECT_NE(e.find("walls.size"), std::string::npos) << e;

  e = errorOf(R"({"backdrop": {"photo": "plain", "shape": "hexagon"}})");
  EXPECT_NE(e.find("key 'backdrop.shape'"), std::string::npos) << e;
  EXPECT_NE(e.find(R"(expected one of "sphere", "cylinder", "box", got "hexagon")"), std::string::npos) << e;
  e = errorOf(R"({"backdrop": {"photo": "plain"}, "match": {"startPositions": "bench"}})");
  EXPECT_NE(e.find(file + ": key 'match.startPositions': expected one of \"sideLines\", \"scene\""), std::string::npos)
      << e;
  e = errorOf(R"({"backdrop": {"photo": "plain"}, "kick": {"reach": -0.1}})");
  EXPECT_NE(e.find(file + ": key 'kick.reach': must be a finite number > 0, got -0.1"), std::string::npos) << e;

  e = errorOf(R"({"backdrop": {"photo": "plain"},)");
  EXPECT_NE(e.find(file), std::string::npos) << e;
}

TEST_F(SceneFile, AFieldThePhysicsOrTheMemoryCannotTakeIsAnErrorNamingFileAndKey)
{
  // ballRadius 0 and goalHeight -1 reached ODE's dMassCheck (SIGABRT); a 1e9 m field the
  // overview and plots, which ran out of memory.
  const std::filesystem::path root = dir / "Config", fieldFile = root / "Locations" / "Odd" / "fieldDimensions.json";
  std::filesystem::create_directories(fieldFile.parent_path());
  for(const auto& [given, expected] :
      {std::pair{R"({"ballRadius": 0})", "key 'ballRadius': must be a finite number > 0, got 0"},
       std::pair{R"({"goalHeight": -1})", "key 'goalHeight': must be a finite number > 0, got -1"},
       std::pair{R"({"fieldLength": 1e9})", "key 'fieldLength': must lie in [0, 100], got 1e+09"}})
  {
    std::ofstream(fieldFile) << given;
    std::string e;
    try
    {
      loadScene(write(R"({"location": "Odd", "backdrop": {"photo": "plain"}})"), dir, root);
    }
    catch(const ConfigError& error)
    {
      e = error.what();
    }
    EXPECT_EQ(e, fieldFile.string() + ": " + expected);
  }
}

TEST_F(SceneFile, NumbersMustBeFiniteAndIntegersFit)
{
  const std::string file = (dir / "scene.json").string();
  // 1e39 is a double JSON reads, but no float: it became inf.
  EXPECT_EQ(errorOf(R"({"backdrop": {"photo": "plain", "radius": 1e39}})"),
            file + ": key 'backdrop.radius': must be a finite number, got 1e+39");
  EXPECT_EQ(errorOf(R"({"backdrop": {"photo": "plain"}, "ball": {"position": [1e39, 0]}})"),
            file + ": key 'ball.position': expected finite [x, y] in metres, got [1e+39,0]");
  // 2^32 + 1 read as an int was team 1.
  const std::string e = errorOf(R"({"backdrop": {"photo": "plain"}, "robots": [{"team": 4294967297, "number": 1}]})");
  EXPECT_NE(e.find("key 'robots[0].team': expected an integer in"), std::string::npos) << e;
}

TEST_F(SceneFile, MissingPhotoSaysToRunSetup)
{
  const std::string e = errorOf(R"({"backdrop": {"photo": "nowhere"}})");
  EXPECT_NE(e.find("backdrop.photo"), std::string::npos) << e;
  EXPECT_NE(e.find("nowhere.png"), std::string::npos) << e;
  EXPECT_NE(e.find("Make/setup.sh"), std::string::npos) << e;
  const std::string room =
      errorOf(R"({"backdrop": {"photo": "nowhere", "shape": "box", "size": [9.4, 7.4], "height": 3}})");
  EXPECT_NE(room.find("backdrop.photo"), std::string::npos) << room;
  EXPECT_NE(room.find("Make/setup.sh"), std::string::npos) << room;
}
} // namespace tessera
