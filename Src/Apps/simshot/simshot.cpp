// simshot: renders a scene as one robot sees it — its upper and lower camera — and the
// field from above, to PNG. The robot is a scene robot (--player TEAM:NUMBER), optionally
// moved (--pose X Y ROTATION, global frame, m and rad) and with its head turned
// (--head YAW PITCH, rad); --time T simulates T seconds first (backdrop changes, rolling ball).
// With --images DIR it takes pictures at random poses instead, in the layout logimport reads.
#include "Evaluation/RenderedImageSet.h"
#include "Framework/App.h"
#include "Framework/Config.h"
#include "Representations/Infrastructure/CameraInfo.h"
#include "Simulator/Renderer.h"
#include "Simulator/RobotPlacement.h"
#include "Simulator/Scene.h"
#include "Simulator/World.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

using namespace tessera;

namespace
{
const char* usage = "usage: simshot [--config DIR] SCENE.json [--player TEAM:NUMBER] [--pose X Y ROTATION]\n"
                    "               [--head YAW PITCH] [--time SECONDS] [--out DIR] [--overview WIDTHxHEIGHT]\n"
                    "               [--robot R] [--location L] [--scenario S]  (location default: the scene's)\n"
                    "Writes DIR/upper.png, DIR/lower.png and DIR/overview.png (DIR defaults to .).\n"
                    "\n"
                    "usage: simshot [--config DIR] SCENE.json --images DIR [--poses N] [--seed S] [--head-yaw RAD]\n"
                    "               [--format jpg|png] [--jpeg-quality Q] [--log LOG] [--player TEAM:NUMBER]\n"
                    "               [--robot R] [--location L] [--head-pitch LOW HIGH] [--camera-offset TILT ROLL]\n"
                    "               [--opening-angles WIDTH HEIGHT]\n"
                    "Takes N (default 100) upper-camera pictures at random poses on the field (seed S, default 1),\n"
                    "head yaw uniform within +-RAD (default 1.5), and writes them with DIR/images.csv, the table\n"
                    "logimport reads (true poses; the NAO version V6 with --robot V6, else V5). JPEG at quality Q\n"
                    "(default 90) or PNG; --log also writes the same frames as the simulator delivers them.\n"
                    "  --head-pitch     rad, head pitch uniform within [LOW, HIGH] (default 0 0)\n"
                    "  --camera-offset  rad, the upper camera really sits off its mount by this tilt and roll\n"
                    "                   (instead of the scene's noise), unknown to the table and the log\n"
                    "  --opening-angles rad, its lens's real opening angles (the table and log keep the model's);\n"
                    "                   both for testing a camera calibration (cameracalibrate) against known truth\n";

int shootImageSet(CommandLine& line, const std::string& folder)
{
  RenderedImageSetSetup setup;
  setup.config = ConfigOptions::take(line.arguments());
  const RobotPlacement placement = RobotPlacement::takePlayer(line);
  setup.team = placement.team;
  setup.number = placement.number;
  setup.folder = folder;
  setup.poses = line.count("--poses", setup.poses, 1);
  setup.seed = static_cast<std::uint32_t>(line.count("--seed", static_cast<int>(setup.seed), 0));
  setup.headYawRange = static_cast<float>(line.number("--head-yaw", setup.headYawRange));
  setup.format = line.choice("--format", {"jpg", "png"}, setup.format);
  setup.jpegQuality = line.count("--jpeg-quality", setup.jpegQuality, 1);
  setup.log = line.value("--log", "");
  if(const auto pitch = line.numbers("--head-pitch", 2))
    setup.headPitchLow = static_cast<float>((*pitch)[0]), setup.headPitchHigh = static_cast<float>((*pitch)[1]);
  if(const auto offset = line.numbers("--camera-offset", 2))
  {
    setup.offCamera = true;
    setup.cameraOffset.tilt = static_cast<float>((*offset)[0]);
    setup.cameraOffset.roll = static_cast<float>((*offset)[1]);
  }
  if(const auto angles = line.numbers("--opening-angles", 2))
    setup.openingAngleWidth = static_cast<float>((*angles)[0]),
    setup.openingAngleHeight = static_cast<float>((*angles)[1]);
  setup.scene = line.positional(1, 1).front();
  const int pictures = writeRenderedImageSet(setup);
  std::cout << "simshot: " << pictures << " pictures and images.csv written to " << folder
            << (setup.log.empty() ? "" : ", the rendered frames to " + setup.log.string()) << "\n";
  return exitSuccess;
}

void writePng(const std::filesystem::path& file, int width, int height, const std::vector<std::uint8_t>& rgb)
{
  cv::Mat image(height, width, CV_8UC3, const_cast<std::uint8_t*>(rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(image, bgr, cv::COLOR_RGB2BGR);
  if(!cv::imwrite(file.string(), bgr))
    throw std::runtime_error(file.string() + ": cannot be written");
  std::cout << "simshot: wrote " << file.string() << " (" << width << "x" << height << ")\n";
}

int shoot(CommandLine& line)
{
  if(const auto folder = line.option("--images"))
    return shootImageSet(line, *folder);
  const ConfigOptions options = ConfigOptions::take(line.arguments());
  const RobotPlacement placement = RobotPlacement::take(line);
  const double time = line.number("--time", 0.0);
  const std::filesystem::path out = line.value("--out", ".");
  int overviewWidth = 1000, overviewHeight = 0;
  if(const auto overview = line.option("--overview"))
  {
    const std::size_t x = overview->find('x');
    if(x == std::string::npos)
      throw CommandLineError("--overview wants WIDTHxHEIGHT, not '" + *overview + "'");
    overviewWidth = toCount("--overview", overview->substr(0, x), 16);
    overviewHeight = toCount("--overview", overview->substr(x + 1), 16);
  }
  const std::string scenePath = line.positional(1, 1).front();

  const Scene scene = loadScene(scenePath, {}, options.root);
  const Config config = Config::fromOptions(options, scene.location);
  RobotDimensions dimensions;
  config.loadInto("robotDimensions", dimensions);
  CameraIntrinsics intrinsics;
  config.loadInto("cameraIntrinsics", intrinsics);

  World world(scene, dimensions);
  const int index = placement.apply(world);
  while(world.time() + 0.5 * World::stepSize < time)
    world.step();

  Renderer renderer(scene, dimensions);
  std::filesystem::create_directories(out);
  const RenderState state = world.renderState();
  std::vector<std::uint8_t> rgb;
  for(const CameraInfo& info : {intrinsics.upper, intrinsics.lower})
  {
    const bool upper = info.camera == CameraId::upper;
    renderer.renderCameraRgb(world.cameraPose(index, upper), info, state, index, rgb);
    writePng(out / (upper ? "upper.png" : "lower.png"), info.width, info.height, rgb);
  }
  if(overviewHeight == 0)
    overviewHeight = static_cast<int>(overviewWidth * overviewArea(scene).y() / overviewArea(scene).x());
  renderer.renderOverview(overviewWidth, overviewHeight, state, rgb);
  writePng(out / "overview.png", overviewWidth, overviewHeight, rgb);
  return exitSuccess;
}
} // namespace

int main(int argc, char** argv)
{
  return runApp(argc, argv, usage, shoot);
}
