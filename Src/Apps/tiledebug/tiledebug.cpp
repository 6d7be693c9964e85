// tiledebug: the compass's first two steps in one picture, like Fig. 1(a) and Fig. 3 of
// Bader et al. (2012): a camera image with the projected background tiles drawn on it
// (index, outline, horizon, and the field's outer and centre lines as the camera matrix
// projects them) and below it each tile's 14-bin histogram as a bar chart
// framed in the tile's colour. The image is either rendered from a simulator scene as a
// robot there sees it (--scene), or read from a file (--image, any format OpenCV reads)
// and paired with the pose and head angles given on the command line.
#include "Evaluation/DebugDrawing.h"
#include "Framework/App.h"
#include "Framework/Cycle.h"
#include "Libs/Geometry/PolygonScan.h"
#include "Representations/Configuration/BackgroundWall.h"
#include "Representations/Infrastructure/Image.h"
#include "Representations/Infrastructure/JointAngles.h"
#include "Representations/Modeling/RobotPose.h"
#include "Representations/Perception/BackgroundTiles.h"
#include "Representations/Perception/CameraMatrix.h"
#include "Representations/Perception/TileHistograms.h"
#include "Representations/Perception/TorsoMatrix.h"
#include "Simulator/Renderer.h"
#include "Simulator/RobotPlacement.h"
#include "Simulator/Scene.h"
#include "Simulator/World.h"
#include "Simulator/YuvConversion.h"
#include "Tools/Geometry/Projection.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <iomanip>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

using namespace tessera;

namespace
{
const char* usage =
    "usage: tiledebug [--config DIR] [--robot R] [--location L] [--scenario S]\n"
    "                 (--scene SCENE.json [--player TEAM:NUMBER] | --image FILE)\n"
    "                 [--pose X Y ROTATION] [--head YAW PITCH] [--camera upper|lower] [--out FILE.png]\n"
    "With --scene the pose is in the scene's global frame (team 1 plays towards +x) and defaults\n"
    "to the player's start pose and the location to the scene's; with --image it is the field\n"
    "pose the image was taken from.\n"
    "Writes FILE.png (default tiledebug.png) and prints the tiles found.\n";

cv::Mat drawPicture(const Image& image, const CameraMatrix& cameraMatrix, const CameraInfo& cameraInfo,
                    const FieldDimensions& field, const BackgroundTiles& tiles, const TileHistograms& histograms)
{
  const int scale = image.width < 640 ? 2 : 1;
  cv::Mat camera = imageToBgr(image);
  if(scale != 1)
    cv::resize(camera, camera, cv::Size(), scale, scale, cv::INTER_NEAREST);
  const auto point = [&](const Eigen::Vector2f& p)
  {
    return cv::Point(static_cast<int>(std::lround(p.x() * scale * 16.f)),
                     static_cast<int>(std::lround(p.y() * scale * 16.f)));
  };

  // The field's outer lines and centre line as the camera matrix projects them: where they
  // miss the lines in the picture, the camera matrix (or the pose) is off.
  const float hl = field.halfLength(), hw = field.halfWidth();
  const Eigen::Vector2f lines[][2] = {{{-hl, -hw}, {hl, -hw}},
                                      {{hl, -hw}, {hl, hw}},
                                      {{hl, hw}, {-hl, hw}},
                                      {{-hl, hw}, {-hl, -hw}},
                                      {{0.f, -hw}, {0.f, hw}}};
  for(const auto& line : lines)
  {
    std::optional<Eigen::Vector2f> last;
    for(int k = 0; k <= 100; ++k)
    {
      const Eigen::Vector2f onField = line[0] + (line[1] - line[0]) * (static_cast<float>(k) / 100.f);
      const std::optional<Eigen::Vector2f> pixel =
          fieldToImage({onField.x(), onField.y(), 0.f}, tiles.robotPose, cameraMatrix, cameraInfo, 0.2f);
      if(pixel && last)
        cv::line(camera, point(*last), point(*pixel), cv::Scalar(255, 255, 0), 1, cv::LINE_AA, 4);
      last = pixel;
    }
  }

  const Horizon h = horizon(cameraMatrix, cameraInfo);
  if(h.yAt(0.f) && h.yAt(static_cast<float>(cameraInfo.width)))
    cv::line(camera, point({0.f, *h.yAt(0.f)}), point({static_cast<float>(cameraInfo.width), *h.yAt(cameraInfo.width)}),
             cv::Scalar(0, 255, 255), 1, cv::LINE_AA, 4);

  drawTiles(camera, tiles, scale);
  // The charts in image order, left to right (decreasing bearing), so that they read like the image.
  std::vector<std::size_t> order(tiles.tiles.size());
  for(std::size_t i = 0; i < order.size(); ++i)
    order[i] = order.size() - 1 - i;

  const int cellWidth = 80, cellHeight = 84, margin = 6;
  const int perRow = std::max(1, camera.cols / cellWidth);
  const int panelRows = static_cast<int>((order.size() + perRow - 1) / perRow);
  cv::Mat picture(camera.rows + std::max(1, panelRows) * cellHeight + 18, camera.cols, CV_8UC3, cv::Scalar(90, 90, 90));
  camera.copyTo(picture(cv::Rect(0, 0, camera.cols, camera.rows)));
  cv::putText(picture,
              std::to_string(tiles.tiles.size()) + " tiles" + (tiles.isValid ? "" : " (no valid pose)") +
                  ", 14 bins: black, white, then dark / middle / light x (Cb-, Cr-) (Cb+, Cr-) "
                  "(Cb-, Cr+) (Cb+, Cr+)",
              cv::Point(4, camera.rows + 13), cv::FONT_HERSHEY_SIMPLEX, 0.33, cv::Scalar(255, 255, 255), 1,
              cv::LINE_AA);
  for(std::size_t k = 0; k < order.size() && histograms.isValid; ++k)
  {
    const std::size_t i = order[k];
    const VisibleTile& t = tiles.tiles[i];
    const ColourHistogram& histogram = histograms.histograms[i];
    const cv::Point origin(static_cast<int>(k % perRow) * cellWidth,
                           camera.rows + 18 + static_cast<int>(k / perRow) * cellHeight);
    const cv::Rect frame(origin.x + margin / 2, origin.y + margin / 2, cellWidth - margin, cellHeight - margin);
    cv::rectangle(picture, frame, tileColour(t.index), 2);
    cv::putText(picture, std::to_string(t.index), origin + cv::Point(margin, 16), cv::FONT_HERSHEY_SIMPLEX, 0.4,
                tileColour(t.index), 1, cv::LINE_AA);
    drawHistogram(picture, cv::Rect(frame.x + 4, frame.y + 20, frame.width - 8, frame.height - 24), histogram);
  }
  return picture;
}

int drawTileDebug(CommandLine& line)
{
  const ConfigOptions options = ConfigOptions::take(line.arguments());
  const std::string scenePath = line.value("--scene", ""), imagePath = line.value("--image", "");
  const std::string out = line.value("--out", "tiledebug.png");
  const CameraId camera =
      line.choice("--camera", {"upper", "lower"}, "upper") == "upper" ? CameraId::upper : CameraId::lower;
  const RobotPlacement placement = RobotPlacement::take(line);
  line.positional(0, 0);
  if(scenePath.empty() == imagePath.empty())
    throw CommandLineError("give either --scene or --image (see --help)");
  // A scene's location is the default one.
  std::optional<Scene> loaded;
  if(!scenePath.empty())
    loaded = loadScene(scenePath, {}, options.root);
  const Config config = Config::fromOptions(options, loaded ? loaded->location : std::string());

  // The compass's first two steps, fed as the platform would feed them.
  Cycle cycle(config, ModulesConfig{{"Image", "CameraInfo", "JointAngles", "TorsoMatrix", "RobotPose",
                                     "FieldDimensions", "BackgroundModel"},
                                    {{"RobotDimensions", "ConfigurationDataProvider"},
                                     {"CameraCalibration", "ConfigurationDataProvider"},
                                     {"CameraIntrinsics", "ConfigurationDataProvider"},
                                     {"BackgroundWall", "BackgroundWallProvider"},
                                     {"CameraMatrix", "CameraMatrixProvider"},
                                     {"BackgroundTiles", "TileProjector"},
                                     {"TileHistograms", "HistogramProvider"}}});
  Blackboard& b = cycle.blackboard();
  const CameraInfo info = b.get<CameraIntrinsics>()[camera];
  b.provide<CameraInfo>() = info;
  Image& image = b.provide<Image>();
  TorsoMatrix& torso = b.provide<TorsoMatrix>();
  RobotPose& robotPose = b.provide<RobotPose>();
  JointAngles& joints = b.provide<JointAngles>();

  if(loaded)
  {
    const Scene& scene = *loaded;
    b.provide<FieldDimensions>() = scene.field;
    World world(scene, b.get<RobotDimensions>());
    const int index = placement.apply(world);
    const SimulatedNao& robot = world.robots()[static_cast<std::size_t>(index)];
    // The global frame serves as the field frame: the tiles' indices are global ones.
    robotPose.pose = robot.pose;
    const Eigen::Isometry3f ground = Eigen::Translation3f(robot.pose.translation.x(), robot.pose.translation.y(), 0.f) *
                                     Eigen::AngleAxisf(robot.pose.rotation, Eigen::Vector3f::UnitZ());
    torso.pose = ground.inverse() * world.torsoPose(index);
    joints.headYaw = robot.headYaw;
    joints.headPitch = robot.headPitch;
    Renderer renderer(scene, b.get<RobotDimensions>());
    renderer.renderCamera(world.cameraPose(index, camera == CameraId::upper), info, world.renderState(), index, image);
  }
  else
  {
    cv::Mat bgr = cv::imread(imagePath, cv::IMREAD_COLOR);
    if(bgr.empty())
      throw std::runtime_error(imagePath + ": cannot be read as an image");
    if(bgr.cols != info.width || bgr.rows != info.height)
    {
      std::cerr << "tiledebug: " << imagePath << " is " << bgr.cols << "x" << bgr.rows << ", scaled to the "
                << info.width << "x" << info.height << " of the " << (camera == CameraId::upper ? "upper" : "lower")
                << " camera\n";
      cv::resize(bgr, bgr, cv::Size(info.width, info.height), 0, 0, cv::INTER_AREA);
    }
    cv::Mat rgba;
    cv::cvtColor(bgr, rgba, cv::COLOR_BGR2RGBA);
    rgbaToYuyv(rgba.data, rgba.cols, rgba.rows, rgba.cols, false, image);
    config.loadInto("fieldDimensions", b.provide<FieldDimensions>());
    robotPose.pose = placement.pose.value_or(Pose2f());
    joints.headYaw = placement.head ? placement.head->yaw : 0.f;
    joints.headPitch = placement.head ? placement.head->pitch : 0.f;
  }
  image.camera = camera;
  robotPose.isValid = true;
  cycle.run();

  const BackgroundTiles& tiles = b.get<BackgroundTiles>();
  const TileHistograms& histograms = b.get<TileHistograms>();
  std::cout << "tiledebug: pose (" << robotPose.pose.translation.x() << ", " << robotPose.pose.translation.y() << ", "
            << robotPose.pose.rotation << "), " << tiles.tiles.size() << " of " << b.get<BackgroundWall>().size()
            << " wall tiles in view\n  index row column bearing(deg) distance(m) pixels  top bins\n";
  for(std::size_t i = 0; i < tiles.tiles.size(); ++i)
  {
    const VisibleTile& t = tiles.tiles[i];
    const ColourHistogram& h = histograms.histograms[i];
    std::vector<std::size_t> bins(ColourHistogram::numberOfBins);
    for(std::size_t k = 0; k < bins.size(); ++k)
      bins[k] = k;
    std::sort(bins.begin(), bins.end(), [&](std::size_t x, std::size_t y) { return h[x] > h[y]; });
    std::cout << std::fixed << std::setprecision(1) << std::setw(7) << t.index << std::setw(4) << t.row << std::setw(7)
              << t.column << std::setw(13) << t.bearing * 180.f / pi << std::setw(12) << std::setprecision(2)
              << t.distance << std::setw(8) << static_cast<int>(h.pixelCount) << "  ";
    for(std::size_t k = 0; k < 3; ++k)
      std::cout << bins[k] << ":" << std::setprecision(2) << h[bins[k]] << " ";
    std::cout << "\n";
  }
  // What the thresholds act on: the spread of luma and chroma radius over the tiles' pixels.
  std::vector<float> lumas, radii;
  for(const VisibleTile& t : tiles.tiles)
    scanPolygon(t.quad, image.width, image.height,
                [&](int row, int begin, int end)
                {
                  for(int x = begin; x < end; ++x)
                  {
                    lumas.push_back(image.y(x, row));
                    radii.push_back(std::hypot(image.u(x, row) - 128.f, image.v(x, row) - 128.f));
                  }
                });
  if(!lumas.empty())
  {
    std::sort(lumas.begin(), lumas.end());
    std::sort(radii.begin(), radii.end());
    const auto at = [](const std::vector<float>& v, float q)
    { return v[static_cast<std::size_t>(q * (v.size() - 1))]; };
    std::cout << std::setprecision(1) << "  tile pixels: Y 10/50/90% " << at(lumas, 0.1f) << " / " << at(lumas, 0.5f)
              << " / " << at(lumas, 0.9f) << ", chroma radius 10/50/90% " << at(radii, 0.1f) << " / " << at(radii, 0.5f)
              << " / " << at(radii, 0.9f) << "\n";
  }
  const cv::Mat picture = drawPicture(image, b.get<CameraMatrix>(), info, b.get<FieldDimensions>(), tiles, histograms);
  if(!cv::imwrite(out, picture))
    throw std::runtime_error(out + ": cannot be written");
  std::cout << "tiledebug: wrote " << out << " (" << picture.cols << "x" << picture.rows << ")\n";
  return exitSuccess;
}
} // namespace

int main(int argc, char** argv)
{
  return runApp(argc, argv, usage, drawTileDebug);
}
