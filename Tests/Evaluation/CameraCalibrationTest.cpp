// Camera calibration from the field's markings on rendered images of known truth: the
// simulator's upper camera sits off its mount by a tilt and roll (and looks through a lens
// of other opening angles) that the log does not know; the calibration finds them again
// from the field lines the perception sees (within 0.2 deg and 0.5 deg). Images that show
// no field lines, too few points and poses that are wrong are errors, not calibrations.
#include "Evaluation/LogCalibration.h"

#include "Evaluation/RenderedImageSet.h"
#include "Libs/Math/Angle.h"

#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

namespace tessera
{
namespace
{
constexpr float trueTilt = degToRad(2.f), trueRoll = degToRad(-1.5f);
// The model's (V4/V5) 60.97 x 47.64 deg; the lens here 1.5 deg wider and 1 deg taller.
constexpr float modelWidth = 1.064127f, modelHeight = 0.831475f;
constexpr float trueWidth = modelWidth + degToRad(1.5f), trueHeight = modelHeight + degToRad(1.f);

class CameraCalibrationFromImages : public ::testing::Test
{
protected:
  static std::filesystem::path dir;

  /** Renders `poses` frames of Lab2012 into dir/<name>.log with the camera off as given. */
  static void render(const std::string& name, int poses, float width, float height, float pitchLow, float pitchHigh)
  {
    RenderedImageSetSetup set;
    set.scene = "Scenes/Lab2012.json";
    set.folder = dir / name;
    set.poses = poses;
    set.seed = 11;
    set.headYawRange = 1.2f;
    set.headPitchLow = pitchLow;
    set.headPitchHigh = pitchHigh;
    set.format = "png";
    set.offCamera = true;
    set.cameraOffset.tilt = trueTilt;
    set.cameraOffset.roll = trueRoll;
    set.openingAngleWidth = width;
    set.openingAngleHeight = height;
    set.log = dir / (name + ".log");
    writeRenderedImageSet(set);
  }

  static void SetUpTestSuite()
  {
    dir = std::filesystem::temp_directory_path() / ("tessera-calibration-" + std::to_string(std::random_device{}()));
    render("mount", 12, 0.f, 0.f, 0.f, 0.3f);
    render("lens", 24, trueWidth, trueHeight, 0.f, 0.3f);
    // Head raised to its limit: the upper camera sees no ground at all.
    render("sky", 3, 0.f, 0.f, -0.672f, -0.672f);
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(dir); }

  static LogCalibrationSetup setup(const std::string& name)
  {
    LogCalibrationSetup s;
    s.log = dir / (name + ".log");
    s.location = "Lab2012";
    return s;
  }

  static std::string errorOf(const LogCalibrationSetup& s)
  {
    try
    {
      calibrateFromLog(s);
    }
    catch(const std::exception& e)
    {
      return e.what();
    }
    return "no error";
  }
};
std::filesystem::path CameraCalibrationFromImages::dir;

double valueOf(const CameraCalibrationResult& r, const std::string& name)
{
  for(const FittedValue& v : r.values)
    if(v.name == name)
      return v.value;
  ADD_FAILURE() << "no value " << name;
  return 0.0;
}
} // namespace

TEST_F(CameraCalibrationFromImages, RecoversTheCamerasTiltAndRollOffTheMount)
{
  const LogCalibration c = calibrateFromLog(setup("mount"));
  const CameraCalibrationResult& r = c.result;
  EXPECT_EQ(c.truth, "GroundTruthRobotPose");
  EXPECT_NEAR(radToDeg(static_cast<float>(valueOf(r, "tilt"))), radToDeg(trueTilt), 0.2f) << logCalibrationText(c);
  EXPECT_NEAR(radToDeg(static_cast<float>(valueOf(r, "roll"))), radToDeg(trueRoll), 0.2f) << logCalibrationText(c);
  EXPECT_FLOAT_EQ(r.calibrated.calibration.upperCamera.tilt, static_cast<float>(valueOf(r, "tilt")));
  EXPECT_EQ(r.calibrated.calibration.lowerCamera.tilt, 0.f); // the other camera untouched
  // A few degrees of tilt put the lines far off; the calibrated camera puts them on the markings.
  EXPECT_GT(r.medianBefore, 5.f);
  EXPECT_LT(r.medianAfter, 1.5f);
  EXPECT_GE(r.imagesUsed, 8);
}

TEST_F(CameraCalibrationFromImages, RecoversTheOpeningAnglesGivenSeveralImages)
{
  LogCalibrationSetup s = setup("lens");
  s.settings.openingAngles = true;
  const LogCalibration c = calibrateFromLog(s);
  const CameraCalibrationResult& r = c.result;
  EXPECT_NEAR(radToDeg(static_cast<float>(valueOf(r, "tilt"))), radToDeg(trueTilt), 0.2f) << logCalibrationText(c);
  EXPECT_NEAR(radToDeg(static_cast<float>(valueOf(r, "roll"))), radToDeg(trueRoll), 0.2f) << logCalibrationText(c);
  EXPECT_NEAR(radToDeg(static_cast<float>(valueOf(r, "openingAngleWidth"))), radToDeg(trueWidth), 0.5f)
      << logCalibrationText(c);
  EXPECT_NEAR(radToDeg(static_cast<float>(valueOf(r, "openingAngleHeight"))), radToDeg(trueHeight), 0.5f)
      << logCalibrationText(c);
  EXPECT_FLOAT_EQ(r.calibrated.openingAngleWidth, static_cast<float>(valueOf(r, "openingAngleWidth")));
  EXPECT_LT(r.medianAfter, 1.5f);
}

TEST_F(CameraCalibrationFromImages, ImagesWithoutFieldLinesAreAnErrorNotACalibration)
{
  const std::string error = errorOf(setup("sky"));
  EXPECT_NE(error.find("no field markings seen in 3 images of camera upper"), std::string::npos) << error;
}

TEST_F(CameraCalibrationFromImages, TooFewPointsAreAnErrorNamingTheSetting)
{
  LogCalibrationSetup s = setup("mount");
  s.settings.minPoints = 1000000;
  std::string error = errorOf(s);
  EXPECT_NE(error.find("minPoints is 1000000"), std::string::npos) << error;
  // The opening angles from fewer images than asked for.
  s = setup("mount");
  s.settings.openingAngles = true;
  s.settings.minAngleImages = 50;
  error = errorOf(s);
  EXPECT_NE(error.find("the opening angles need at least minAngleImages (50)"), std::string::npos) << error;
  // The lower camera took none of them.
  s = setup("mount");
  s.camera = CameraId::lower;
  error = errorOf(s);
  EXPECT_NE(error.find("no frame with an image of camera lower"), std::string::npos) << error;
}

TEST_F(CameraCalibrationFromImages, WrongPosesAreRefusedNotFittedAway)
{
  // A table of true poses 0.6 m and 20 deg off the real ones, joined to the frames by time.
  const std::filesystem::path table = dir / "wrong.csv";
  {
    std::ifstream images(dir / "mount" / "images.csv");
    std::ofstream out(table);
    out.precision(17); // the times as the image table has them, so that each frame meets its row
    out << "time,x,y,heading\n";
    std::string line;
    std::getline(images, line); // the header: image,time,x,y,heading,...
    while(std::getline(images, line))
    {
      std::vector<double> v;
      std::stringstream fields(line.substr(line.find(',') + 1));
      for(std::string f; v.size() < 4 && std::getline(fields, f, ',');)
        v.push_back(std::stod(f));
      out << v[0] << "," << v[1] + 0.6 << "," << v[2] << "," << v[3] + 0.35 << "\n";
    }
  }
  LogCalibrationSetup s = setup("mount");
  s.truth.table = table;
  s.truth.maxGap = 1.0;
  const std::string error = errorOf(s);
  EXPECT_NE(error.find("do not fit the markings"), std::string::npos) << error;
}
} // namespace tessera

namespace tessera
{
TEST_F(CameraCalibrationFromImages, ATableInWallClockTimeNeedsALogThatSaysWhenItsClockStarted)
{
  // An imported log has no epochAtStart (only tessera --record writes it): said, not guessed.
  LogCalibrationSetup s = setup("mount");
  s.truth.table = dir / "mount" / "images.csv"; // an image table serves as a table of poses
  s.truth.epoch = true;
  const std::string error = errorOf(s);
  EXPECT_NE(error.find("--truth-offset epoch needs the log's epochAtStart"), std::string::npos) << error;
  // In the log's own clock the image table's times are the frames' own: the same calibration.
  s.truth.epoch = false;
  const LogCalibration c = calibrateFromLog(s);
  EXPECT_EQ(c.truth, "table " + s.truth.table.string());
  EXPECT_NEAR(radToDeg(c.result.calibrated.calibration.upperCamera.tilt), radToDeg(trueTilt), 0.2f);
}
} // namespace tessera
