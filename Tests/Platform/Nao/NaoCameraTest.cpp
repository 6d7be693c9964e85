// The V4L2 camera where no camera is: clear errors naming the device; the copy of a
// driver frame with padded rows; the choice of device names.
#include "Platform/Nao/NaoCamera.h"
#include "Platform/Nao/NaoRobot.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

using namespace tessera;

namespace
{
std::string errorOf(const NaoCamera::Settings& settings)
{
  try
  {
    NaoCamera camera(settings);
  }
  catch(const CameraError& e)
  {
    return e.what();
  }
  return "no error";
}
} // namespace

TEST(NaoCamera, MissingDeviceIsAnErrorNamingIt)
{
  NaoCamera::Settings settings;
  settings.device = "/dev/tessera-no-such-video7";
  const std::string error = errorOf(settings);
  EXPECT_NE(error.find("camera upper (/dev/tessera-no-such-video7): cannot open: No such file or directory"),
            std::string::npos)
      << error;
}

TEST(NaoCamera, AFileThatIsNoCameraIsAnErrorNamingIt)
{
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("tessera-not-a-camera-" + std::to_string(::getpid()));
  std::ofstream(file) << "not a camera";
  NaoCamera::Settings settings;
  settings.device = file.string();
  settings.camera = CameraId::lower;
  const std::string error = errorOf(settings);
  std::filesystem::remove(file);
  EXPECT_NE(error.find("camera lower (" + file.string() + "): not a Video4Linux2 device"), std::string::npos) << error;
}

TEST(NaoCamera, OddWidthIsRefusedBeforeOpening)
{
  NaoCamera::Settings settings;
  settings.device = "/dev/null";
  settings.width = 321;
  const std::string error = errorOf(settings);
  EXPECT_NE(error.find("YUYV needs a positive, even width"), std::string::npos) << error;
}

TEST(NaoCamera, CopiesPaddedRowsIntoAPackedImage)
{
  // 4 x 2 pixels: 8 bytes a row, padded by the driver to 12.
  std::vector<std::uint8_t> frame(12 * 2, 0xee);
  for(int y = 0; y < 2; ++y)
    for(int i = 0; i < 8; ++i)
      frame[static_cast<std::size_t>(12 * y + i)] = static_cast<std::uint8_t>(10 * y + i);
  Image image;
  copyYuyvFrame(frame.data(), frame.size(), 12, 4, 2, image, "/dev/video0");
  ASSERT_EQ(image.width, 4);
  ASSERT_EQ(image.height, 2);
  EXPECT_EQ(image.yuyv, (std::vector<std::uint8_t>{0, 1, 2, 3, 4, 5, 6, 7, 10, 11, 12, 13, 14, 15, 16, 17}));
  EXPECT_EQ(image.y(1, 1), 12);
  EXPECT_EQ(image.u(1, 1), 11);
  EXPECT_EQ(image.v(1, 1), 13);

  // The last row needs no padding: 12 + 8 bytes are enough, 19 are not.
  copyYuyvFrame(frame.data(), 20, 12, 4, 2, image, "/dev/video0");
  try
  {
    copyYuyvFrame(frame.data(), 19, 12, 4, 2, image, "/dev/video0");
    FAIL() << "a short frame was copied";
  }
  catch(const CameraError& e)
  {
    EXPECT_NE(std::string(e.what()).find("/dev/video0: frame of 19 bytes, a 4x2 YUYV frame needs 20"),
              std::string::npos)
        << e.what();
  }
}

TEST(NaoCamera, DeviceNamesPreferTheConfiguredThenTheFirstThatExists)
{
  EXPECT_EQ(cameraDevice("/dev/video5", {"/dev/video-top", "/dev/video0"}), "/dev/video5");
  EXPECT_EQ(cameraDevice("", {"/tessera/none", "/dev/null"}), "/dev/null");
  EXPECT_EQ(cameraDevice("", {"/tessera/none", "/tessera/neither"}), "/tessera/neither");
}

TEST(NaoRobot, WithoutCamerasTheErrorNamesTheDevice)
{
  NaoPlatformParameters parameters;
  parameters.upperCameraDevice = "/dev/tessera-no-such-video0";
  try
  {
    NaoRobot robot(parameters, CameraIntrinsics{}, RobotDimensions{}, NaoRobotOptions{});
    FAIL() << "a robot without cameras started";
  }
  catch(const CameraError& e)
  {
    EXPECT_NE(std::string(e.what()).find("/dev/tessera-no-such-video0"), std::string::npos) << e.what();
  }
}
