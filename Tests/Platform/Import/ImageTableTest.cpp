// The image table (logimport's CSV) on hand-made tables: what each column says, the options'
// flips and offset worked out by hand, and every kind of malformed line named by line and column.
#include "Platform/Import/ImageTable.h"

#include "Libs/Math/Angle.h"

#include <gtest/gtest.h>

#include <sstream>

namespace tessera
{
namespace
{
const std::string header = "image,time,x,y,heading,head_yaw,head_pitch,torso_roll,torso_pitch,camera,nao\n";

std::vector<ImageRow> parse(const std::string& text, const ImageTableOptions& options = {})
{
  std::istringstream stream(text);
  return parseImageTable(stream, "t.csv", "/data", options);
}

/** The message of the ImportError that parsing `text` throws, or "" if it throws none. */
std::string errorOf(const std::string& text, const ImageTableOptions& options = {})
{
  try
  {
    parse(text, options);
  }
  catch(const ImportError& e)
  {
    return e.what();
  }
  return "";
}
} // namespace

TEST(ImageTable, EachColumnSaysWhatTheHeaderNamesIt)
{
  const auto rows = parse("# a comment line\n" + header + "\n" +
                          "a.jpg, 0.5, 1.25, -0.75, 0.3, 0.4, 0.1, -0.02, 0.05, upper, V6\n"
                          "/abs/b.png, 1, 0, 0, -3.1, 0, 0, 0, 0, lower, V5\n");
  ASSERT_EQ(rows.size(), 2u);
  const ImageRow& a = rows[0];
  EXPECT_EQ(a.line, 4);
  EXPECT_EQ(a.image, std::filesystem::path("/data/a.jpg"));
  EXPECT_DOUBLE_EQ(a.time, 0.5);
  EXPECT_FLOAT_EQ(a.pose.translation.x(), 1.25f);
  EXPECT_FLOAT_EQ(a.pose.translation.y(), -0.75f);
  EXPECT_FLOAT_EQ(a.pose.rotation, 0.3f);
  EXPECT_FLOAT_EQ(a.headYaw, 0.4f);
  EXPECT_FLOAT_EQ(a.headPitch, 0.1f);
  EXPECT_FLOAT_EQ(a.torsoRoll, -0.02f);
  EXPECT_FLOAT_EQ(a.torsoPitch, 0.05f);
  EXPECT_EQ(a.camera, CameraId::upper);
  EXPECT_EQ(a.nao, NaoVersion::v6);
  EXPECT_FALSE(a.hipHeight);
  EXPECT_EQ(rows[1].image, std::filesystem::path("/abs/b.png"));
  EXPECT_EQ(rows[1].camera, CameraId::lower);
  EXPECT_EQ(rows[1].nao, NaoVersion::v5);
}

TEST(ImageTable, ColumnsMayComeInAnyOrderAndTheHipHeightIsOptional)
{
  const auto rows = parse("nao,camera,hip_height,image,torso_pitch,torso_roll,head_pitch,head_yaw,heading,y,x,time\n"
                          "V4,upper,0.24,c.jpg,0,0,0,0,1,2,3,4\n"
                          "V4,upper,,d.jpg,0,0,0,0,1,2,3,4\n");
  EXPECT_FLOAT_EQ(*rows[0].hipHeight, 0.24f);
  EXPECT_FLOAT_EQ(rows[0].pose.translation.x(), 3.f);
  EXPECT_DOUBLE_EQ(rows[0].time, 4.0);
  EXPECT_EQ(rows[0].nao, NaoVersion::v4);
  EXPECT_FALSE(rows[1].hipHeight);
}

TEST(ImageTable, DegreesAreTurnedIntoRadians)
{
  ImageTableOptions options;
  options.degrees = true;
  const auto rows = parse(header + "a.jpg,0,0,0,90,-45,10,2,-3,upper,V5\n", options);
  EXPECT_FLOAT_EQ(rows[0].pose.rotation, pi / 2.f);
  EXPECT_FLOAT_EQ(rows[0].headYaw, -pi / 4.f);
  EXPECT_FLOAT_EQ(rows[0].headPitch, degToRad(10.f));
  EXPECT_FLOAT_EQ(rows[0].torsoRoll, degToRad(2.f));
  EXPECT_FLOAT_EQ(rows[0].torsoPitch, degToRad(-3.f));
}

TEST(ImageTable, FlipsMirrorThePoseAndTheOffsetTurnsItAfterwards)
{
  // At (1, 2) looking 30 deg left of +x. Flipping x: (-1, 2), the heading mirrored to 150 deg;
  // flipping y as well: (-1, -2) at -150 deg (the pose turned by 180 deg about the centre);
  // then an offset of 90 deg: -60 deg.
  const std::string table = header + "a.jpg,0,1,2,30,0,0,0,0,upper,V5\n";
  ImageTableOptions options;
  options.degrees = true;
  options.flipX = true;
  ImageRow r = parse(table, options)[0];
  EXPECT_FLOAT_EQ(r.pose.translation.x(), -1.f);
  EXPECT_FLOAT_EQ(r.pose.translation.y(), 2.f);
  EXPECT_NEAR(r.pose.rotation, degToRad(150.f), 1e-6f);
  options.flipY = true;
  r = parse(table, options)[0];
  EXPECT_FLOAT_EQ(r.pose.translation.y(), -2.f);
  EXPECT_NEAR(r.pose.rotation, degToRad(-150.f), 1e-6f);
  options.headingOffset = 90.0;
  r = parse(table, options)[0];
  EXPECT_NEAR(r.pose.rotation, degToRad(-60.f), 1e-6f);
}

TEST(ImageTable, AWrittenRowReadsBackExactly)
{
  ImageRow row;
  row.time = 1.0 / 3.0;
  row.pose = Pose2f(0.1f / 3.f, 1.f / 7.f, -2.f / 9.f);
  row.headYaw = 0.123456789f;
  row.headPitch = -0.3f;
  row.torsoRoll = 1e-7f;
  row.torsoPitch = -0.0123f;
  row.hipHeight = 0.2351f;
  row.nao = NaoVersion::v6;
  const ImageRow back = parse(imageTableHeader() + "\n" + imageTableLine(row, "x, y.png") + "\n")[0];
  EXPECT_EQ(back.image, std::filesystem::path("/data/x, y.png"));
  EXPECT_EQ(back.time, row.time);
  EXPECT_EQ(back.pose.translation, row.pose.translation);
  EXPECT_EQ(back.pose.rotation, row.pose.rotation);
  EXPECT_EQ(back.headYaw, row.headYaw);
  EXPECT_EQ(back.headPitch, row.headPitch);
  EXPECT_EQ(back.torsoRoll, row.torsoRoll);
  EXPECT_EQ(back.torsoPitch, row.torsoPitch);
  EXPECT_EQ(*back.hipHeight, *row.hipHeight);
  EXPECT_EQ(back.nao, NaoVersion::v6);
}

TEST(ImageTable, AMalformedRowIsAnErrorNamingItsLineAndColumn)
{
  const std::string good = "a.jpg,0,1,2,0.5,0,0,0,0,upper,V5\n";
  EXPECT_EQ(errorOf(header + good + "a.jpg,0,1,2,0.5,0,0,0,0,upper\n"),
            "t.csv:3: 10 fields, but the header names 11 columns");
  EXPECT_EQ(errorOf(header + "a.jpg,0,one,2,0.5,0,0,0,0,upper,V5\n"), "t.csv:2: column 'x' (3): 'one' is not a number");
  EXPECT_EQ(errorOf(header + "a.jpg,0,1,2,0.5x,0,0,0,0,upper,V5\n"),
            "t.csv:2: column 'heading' (5): '0.5x' is not a number");
  EXPECT_EQ(errorOf(header + "a.jpg,0,1,2,nan,0,0,0,0,upper,V5\n"),
            "t.csv:2: column 'heading' (5): 'nan' is not a finite number");
  EXPECT_EQ(errorOf(header + "a.jpg,0,1,,0.5,0,0,0,0,upper,V5\n"), "t.csv:2: column 'y' (4): empty, expected a number");
  EXPECT_EQ(errorOf(header + "a.jpg,0,1,2,0.5,2.5,0,0,0,upper,V5\n"),
            "t.csv:2: column 'head_yaw' (6): 2.5 is outside -2.0857 to 2.0857 rad");
  EXPECT_EQ(errorOf(header + "a.jpg,0,1,2,0.5,0,0.6,0,0,upper,V5\n"),
            "t.csv:2: column 'head_pitch' (7): 0.6 is outside -0.672 to 0.5149 rad");
  EXPECT_EQ(errorOf(header + "a.jpg,0,1,2,0.5,0,0,0,1.6,upper,V5\n"),
            "t.csv:2: column 'torso_pitch' (9): 1.6 is outside -1.5708 to 1.5708 rad");
  EXPECT_EQ(errorOf(header + "a.jpg,-1,1,2,0.5,0,0,0,0,upper,V5\n"),
            "t.csv:2: column 'time' (2): -1 is outside 0 to 1e+09 s");
  EXPECT_EQ(errorOf(header + "a.jpg,0,1,200,0.5,0,0,0,0,upper,V5\n"),
            "t.csv:2: column 'y' (4): 200 is outside -100 to 100 m");
  EXPECT_EQ(errorOf(header + "a.jpg,0,1,2,0.5,0,0,0,0,top,V5\n"),
            "t.csv:2: column 'camera' (10): 'top' is none of \"upper\", \"lower\"");
  EXPECT_EQ(errorOf(header + "a.jpg,0,1,2,0.5,0,0,0,0,upper,V7\n"),
            "t.csv:2: column 'nao' (11): 'V7' is none of \"V4\", \"V5\", \"V6\"");
  EXPECT_EQ(errorOf(header + ",0,1,2,0.5,0,0,0,0,upper,V5\n"),
            "t.csv:2: column 'image' (1): empty, expected an image file");
  EXPECT_EQ(errorOf(header + "\"a.jpg,0,1,2,0.5,0,0,0,0,upper,V5\n"),
            "t.csv:2: the quote at character 1 is never closed");
  ImageTableOptions degrees;
  degrees.degrees = true;
  EXPECT_EQ(errorOf(header + "a.jpg,0,1,2,0.5,0,0,95,0,upper,V5\n", degrees),
            "t.csv:2: column 'torso_roll' (8): 95 is outside -90 to 90 deg");
  EXPECT_EQ(errorOf("image,time,x,y,heading,head_yaw,head_pitch,torso_roll,torso_pitch,camera,nao,hip_height\n"
                    "a.jpg,0,1,2,0.5,0,0,0,0,upper,V5,0\n"),
            "t.csv:2: column 'hip_height' (12): 0 is outside 0.01 to 1 m");
}

TEST(ImageTable, AMalformedHeaderOrAnEmptyTableIsAnError)
{
  EXPECT_EQ(errorOf("image,time,x,y,heading,head_yaw,head_pitch,torso_roll,camera,nao\n"),
            "t.csv:1: the header has no column 'torso_pitch' (required: image, time, x, y, heading, head_yaw, "
            "head_pitch, torso_roll, torso_pitch, camera, nao, hip_height; hip_height optional)");
  EXPECT_EQ(errorOf("image,time,x,y,heading,yaw,head_pitch,torso_roll,torso_pitch,camera,nao\n"),
            "t.csv:1: column 6 'yaw' is not a column of an image table (image, time, x, y, heading, head_yaw, "
            "head_pitch, torso_roll, torso_pitch, camera, nao, hip_height)");
  EXPECT_EQ(errorOf("image,time,x,x,y,heading,head_yaw,head_pitch,torso_roll,torso_pitch,camera,nao\n"),
            "t.csv:1: column 'x' is named twice (columns 3 and 4)");
  EXPECT_EQ(errorOf("# only a comment\n\n"),
            "t.csv: no header line (expected the columns image, time, x, y, heading, head_yaw, head_pitch, "
            "torso_roll, torso_pitch, camera, nao, hip_height)");
  EXPECT_EQ(errorOf(header), "t.csv: the header is followed by no image");
}

TEST(ImageTable, AMissingTableFileIsAnErrorNamingIt)
{
  try
  {
    readImageTable("/nonexistent/images.csv");
    FAIL() << "no error";
  }
  catch(const ImportError& e)
  {
    EXPECT_STREQ(e.what(), "/nonexistent/images.csv: cannot be opened");
  }
}

TEST(ImageTable, V4AndV5ShareACameraModelAndV6HasItsOwn)
{
  EXPECT_EQ(cameraModelRobot(NaoVersion::v4), "Default");
  EXPECT_EQ(cameraModelRobot(NaoVersion::v5), "Default");
  EXPECT_EQ(cameraModelRobot(NaoVersion::v6), "V6");
}
} // namespace tessera
