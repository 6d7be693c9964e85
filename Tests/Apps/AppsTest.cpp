// The apps' command-line convention (Framework/App.h), checked on the built executables:
// --help prints the usage on standard output and exits 0, --version prints the revision,
// a bad option, value or input exits 2 with a message naming it, outputs that differ from
// regression expectations exit 1. And logtool's images against simshot's renderings.
#include "AppRun.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#ifdef TESSERA_WITH_SIMULATOR
#include <opencv2/imgcodecs.hpp>
#endif

namespace
{
using tessera::apptest::readText;
using tessera::apptest::Result;

const std::filesystem::path bin = TESSERA_BINARY_DIR "/bin";
const std::string logs = TESSERA_SOURCE_DIR "/Tests/Regression/Logs/";

std::vector<std::string> apps()
{
  std::vector<std::string> names;
  std::stringstream list(TESSERA_APPS);
  for(std::string name; std::getline(list, name, ',');)
    names.push_back(name);
  return names;
}

class Apps : public tessera::apptest::FolderTest
{
protected:
  /** Runs `app arguments` in the source folder, `input` its stdin. */
  Result run(const std::string& app, const std::string& arguments, const std::string& input = "") const
  {
    return runCommand((bin / app).string() + " " + arguments, input);
  }
};

TEST_F(Apps, HelpPrintsTheUsageOnStandardOutputAndExitsZero)
{
  for(const std::string& app : apps())
  {
    const Result result = run(app, "--help");
    EXPECT_EQ(result.status, 0) << app;
    EXPECT_EQ(result.out.rfind("usage: " + app, 0), 0u) << app << " printed: " << result.out;
    EXPECT_EQ(result.err, "") << app;
  }
}

TEST_F(Apps, VersionPrintsTheRevisionAndExitsZero)
{
  for(const std::string& app : apps())
  {
    const Result result = run(app, "--version");
    EXPECT_EQ(result.status, 0) << app;
    ASSERT_GT(result.out.size(), app.size() + 2) << app << " printed: " << result.out;
    EXPECT_EQ(result.out.substr(0, app.size() + 1), app + " ") << app;
    EXPECT_EQ(result.out.back(), '\n') << app;
  }
}

TEST_F(Apps, AnUnknownOptionExitsTwoNamingIt)
{
  for(const std::string& app : apps())
  {
    const Result result = run(app, "--no-such-option");
    EXPECT_EQ(result.status, 2) << app;
    EXPECT_NE(result.err.find("--no-such-option"), std::string::npos) << app << " said: " << result.err;
  }
}

TEST_F(Apps, ABadValueExitsTwoNamingTheOptionOrArgument)
{
  const Result dump = run("logtool", "dump " + logs + "labStanding.log abc");
  EXPECT_EQ(dump.status, 2);
  EXPECT_EQ(dump.err, "logtool: FRAME wants a number, not 'abc'\n");
  const Result beyond = run("logtool", "dump " + logs + "labStanding.log 99");
  EXPECT_EQ(beyond.status, 2);
  EXPECT_NE(beyond.err.find("99"), std::string::npos) << beyond.err;
  const Result camera = run("tessera", "--camera sideways");
  EXPECT_EQ(camera.status, 2);
  EXPECT_EQ(camera.err, "tessera: --camera wants one of upper, lower, both, not 'sideways'\n");
  const Result first = run("replay", logs + "labStanding.log --first -3");
  EXPECT_EQ(first.status, 2);
  EXPECT_EQ(first.err, "replay: --first wants a whole number of at least 0, not '-3'\n");
}

TEST_F(Apps, ANumberThatMeansNothingExitsTwoBeforeAnyWork)
{
  // --duration 0 once played the scene's whole 600 s.
  const Result zero = run("simmatch", "--duration 0 --out " + (folder / "zero").string());
  EXPECT_EQ(zero.status, 2);
  EXPECT_EQ(zero.err, "simmatch: --duration wants a number of seconds > 0, not '0'\n");
  EXPECT_FALSE(std::filesystem::exists(folder / "zero"));
  const Result team = run("simmatch", "--empty-model 3:1 --out " + (folder / "team").string());
  EXPECT_EQ(team.status, 2);
  EXPECT_EQ(team.err, "simmatch: --empty-model: team 1 or 2 and number 1..20, not '3:1'\n");
  const Result player = run("simmatch", "--empty-model 1:2,1 --out " + (folder / "team").string());
  EXPECT_EQ(player.err, "simmatch: --empty-model wants TEAM:NUMBER,... (e.g. 1:2), not '1:2,1'\n");
  EXPECT_FALSE(std::filesystem::exists(folder / "team"));
#ifdef TESSERA_WITH_SIMULATOR
  const Result pose = run("simshot", "Scenes/Lab2012.json --pose nan 0 0 --out " + (folder / "shot").string());
  EXPECT_EQ(pose.status, 2);
  EXPECT_EQ(pose.err, "simshot: --pose wants a number, not 'nan'\n");
#endif
}

TEST_F(Apps, OutputsThatCannotBeWrittenAreErrorsBeforeTheWork)
{
  const Result dot = run("tessera-graph", "--dot /proc/x.dot");
  EXPECT_EQ(dot.status, 2);
  EXPECT_NE(dot.err.find("/proc/x.dot: cannot be written"), std::string::npos) << dot.err;
#ifdef TESSERA_WITH_SIMULATOR
  // A folder nobody may write: simmatch once played the whole match before it failed (or,
  // run as root, wrote into it regardless).
  const std::filesystem::path frozen = folder / "frozen";
  std::filesystem::create_directories(frozen);
  std::filesystem::permissions(frozen, std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
  const Result match = run("simmatch", "--duration 30 --players 1 --out " + frozen.string());
  std::filesystem::permissions(frozen, std::filesystem::perms::owner_all);
  EXPECT_EQ(match.status, 2);
  EXPECT_EQ(match.err,
            "simmatch: " + frozen.string() + ": read-only (no write permission), nothing can be saved there\n");
  EXPECT_FALSE(std::filesystem::exists(frozen / "match-1"));
#endif
}

TEST_F(Apps, AnUnreadableInputExitsTwo)
{
  for(const char* app : {"replay", "logtool info"})
  {
    const Result result = run(app, (folder / "missing.log").string());
    EXPECT_EQ(result.status, 2) << app;
    EXPECT_NE(result.err.find("missing.log"), std::string::npos) << app << " said: " << result.err;
  }
}

TEST_F(Apps, OutputsThatDifferFromTheExpectationsExitOne)
{
  const std::string log = logs + "labStanding.log", expected = logs + "labStanding.expected.json";
  EXPECT_EQ(run("replay", log + " --scenario Replay --expect " + expected).status, 0);
  // The same expectations but for one number: the replay differs there.
  nlohmann::json changed = nlohmann::json::parse(readText(expected));
  changed["frames"][0]["BackgroundTiles"]["robotPose"]["rotation"] = 1.0;
  const std::filesystem::path file = folder / "changed.expected.json";
  std::ofstream(file) << changed.dump();
  for(const std::string& app : {"replay " + log, "tessera --replay " + log})
  {
    const Result result = run(app.substr(0, app.find(' ')),
                              app.substr(app.find(' ') + 1) + " --scenario Replay --expect " + file.string());
    EXPECT_EQ(result.status, 1) << app << ": " << result.err;
    EXPECT_NE(result.out.find("FAILED"), std::string::npos) << app;
  }
}

TEST_F(Apps, ATypoAtTheStepPromptAsksAgainAndTheReplayGoesOn)
{
  // Frame 0, "abc" (asked again), Enter: frame 1, Enter: frame 2, q.
  const Result result = run("replay", logs + "labStanding.log --scenario Replay --step", "abc\n\n\nq\n");
  EXPECT_EQ(result.status, 0) << result.err;
  EXPECT_NE(result.out.find("a frame position wants a number, not 'abc'"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("replayed 3 of"), std::string::npos) << result.out;
}

#ifdef TESSERA_WITH_SIMULATOR
TEST_F(Apps, NeitherCutNorReplayOverwritesItsInputNotEvenThroughALink)
{
  const std::filesystem::path log = folder / "L.log";
  std::filesystem::copy_file(logs + "labStanding.log", log);
  std::filesystem::create_symlink(log, folder / "symlink.log");
  std::filesystem::create_hard_link(log, folder / "hardlink.log");
  const std::string before = readText(log);
  for(const std::string& output : {log.string(), (folder / "symlink.log").string(), (folder / "hardlink.log").string()})
  {
    const Result cut = run("logtool", "cut " + log.string() + " " + output + " 0 3");
    EXPECT_EQ(cut.status, 2) << output;
    EXPECT_NE(cut.err.find("is the log being read"), std::string::npos) << cut.err;
    const Result replay = run("replay", log.string() + " --scenario Replay --out " + output);
    EXPECT_EQ(replay.status, 2) << output;
    EXPECT_NE(replay.err.find("is the log being read"), std::string::npos) << replay.err;
  }
  EXPECT_TRUE(readText(log) == before) << "the input log changed";
}

// A match's logs hold no odometry or game state; logger.json names the scenario they replay in.
TEST_F(Apps, AMatchLogReplaysWithoutAScenario)
{
  const std::string out = (folder / "match").string();
  ASSERT_EQ(
      run("simmatch", "--scene Scenes/Lab2012.json --duration 1 --players 1 --threads 1 --log --out " + out).status, 0);
  const Result replay = run("replay", out + "/match-1/logs/team1-1.log");
  EXPECT_EQ(replay.status, 0) << replay.err;
  EXPECT_NE(replay.err.find("replaying in scenario Replay"), std::string::npos) << replay.err;
  EXPECT_NE(replay.out.find("replayed "), std::string::npos) << replay.out;
}

TEST_F(Apps, PerceptionDebugTakesOnlyACameraItHas)
{
  const Result result = run("perceptiondebug", "Scenes/Lab2012.json --camera both");
  EXPECT_EQ(result.status, 2);
  EXPECT_EQ(result.err, "perceptiondebug: --camera wants one of upper, lower, not 'both'\n");
}

// What the simulator renders, through its YUV and back through logtool, is what simshot
// writes straight from the renderer's RGB: equal but for the camera's image noise and the
// chroma two pixels share. (Decoded as OpenCV's video-range YUV, dark pixels come out darker
// and light ones lighter, by up to 16 levels.)
TEST_F(Apps, LogtoolImagesHaveTheColoursSimshotRenders)
{
  const std::string selection = " --robot Regression --location Default --scenario Oracle";
  const std::string log = (folder / "one.log").string();
  ASSERT_EQ(run("simrecord", "Scenes/Lab2012.json --frames 1 --out " + log + selection).status, 0);
  ASSERT_EQ(run("logtool", "images " + log + " " + (folder / "images").string()).status, 0);
  ASSERT_EQ(
      run("simshot", "Scenes/Lab2012.json --overview 16x16 --out " + (folder / "shot").string() + selection).status, 0);
  const cv::Mat fromLog = cv::imread((folder / "images" / "Image_0.png").string());
  const cv::Mat rendered = cv::imread((folder / "shot" / "upper.png").string());
  ASSERT_FALSE(fromLog.empty());
  ASSERT_EQ(fromLog.size(), rendered.size());
  double difference = 0.0, bias = 0.0; // mean absolute and mean signed difference per channel
  for(int y = 0; y < fromLog.rows; ++y)
    for(int x = 0; x < fromLog.cols; ++x)
      for(int c = 0; c < 3; ++c)
      {
        const int d = fromLog.at<cv::Vec3b>(y, x)[c] - rendered.at<cv::Vec3b>(y, x)[c];
        difference += std::abs(d);
        bias += d;
      }
  const double values = 3.0 * fromLog.rows * fromLog.cols;
  // Measured: 3.5 and 0.2 levels, the image noise; decoded as video range: 7.1 and -2.7.
  EXPECT_LT(difference / values, 5.0);
  EXPECT_LT(std::abs(bias / values), 1.0);
}
#endif
} // namespace

#ifdef TESSERA_WITH_SIMULATOR
TEST_F(Apps, LogimportNamesTheLineAndColumnOfAMalformedTableAndWritesNothing)
{
  std::ofstream(folder / "images.csv")
      << "image,time,x,y,heading,head_yaw,head_pitch,torso_roll,torso_pitch,camera,nao\n"
      << "a.png,0,1,2,0,0,0,0,0,upper,V9\n";
  const Result result = run("logimport", (folder / "images.csv").string() + " --out " + (folder / "out.log").string());
  EXPECT_EQ(result.status, 2);
  EXPECT_EQ(result.err, "logimport: " + (folder / "images.csv").string() +
                            ":2: column 'nao' (11): 'V9' is none of \"V4\", \"V5\", \"V6\"\n");
  EXPECT_FALSE(std::filesystem::exists(folder / "out.log"));
}
#endif

#ifdef TESSERA_WITH_SIMULATOR
TEST_F(Apps, CameracalibrateWritesTheRobotsCalibrationAndRefusesTheDefaultRobot)
{
  // Twelve pictures of a camera 1.5 deg further down and 1 deg rolled than its mount says.
  const std::string log = (folder / "off.log").string();
  ASSERT_EQ(run("simshot", "Scenes/Lab2012.json --images " + (folder / "images").string() +
                               " --poses 12 --seed 3 --head-yaw 1.2 --head-pitch 0 0.3 --format png "
                               "--camera-offset 0.0261799 0.0174533 --log " +
                               log)
                .status,
            0);
  // The robot Default is every uncalibrated robot's: written only where --out says.
  const Result refused = run("cameracalibrate", log + " --location Lab2012");
  EXPECT_EQ(refused.status, 2);
  EXPECT_NE(refused.err.find("the robot is Default"), std::string::npos) << refused.err;
  EXPECT_FALSE(std::filesystem::exists(folder / "robot" / "cameraCalibration.json"));

  const Result written = run("cameracalibrate", log + " --location Lab2012 --out " + (folder / "robot").string());
  ASSERT_EQ(written.status, 0) << written.err;
  EXPECT_NE(written.out.find("tilt"), std::string::npos) << written.out;
  // The file is a cameraCalibration.json the configuration reads: comment, then the values.
  std::ifstream file(folder / "robot" / "cameraCalibration.json");
  std::string comment;
  std::getline(file, comment);
  EXPECT_EQ(comment.rfind("// Found by cameracalibrate from " + log, 0), 0u) << comment;
  const nlohmann::json values = nlohmann::json::parse(file);
  EXPECT_NEAR(values.at("upperCamera").at("tilt").get<double>(), 0.0261799, 0.0035); // 0.2 deg
  EXPECT_NEAR(values.at("upperCamera").at("roll").get<double>(), 0.0174533, 0.0035);
  EXPECT_EQ(values.at("lowerCamera").at("tilt").get<double>(), 0.0);
  EXPECT_FALSE(std::filesystem::exists(folder / "robot" / "cameraIntrinsics.json")); // only with --opening-angles
}
#endif
