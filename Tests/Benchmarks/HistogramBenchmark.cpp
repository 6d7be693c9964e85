// HistogramProvider per frame on a 640 x 480 YUV422 image with the tiles the
// TileProjector finds in a typical view (the image: random bytes, the worst case for the
// look-up tables, or the Lab2012 scene rendered as the robot sees it), and in the same run the
// OpenCV baseline for the same 14-bin histograms: a per-pixel class image, then cv::calcHist with a
// filled polygon mask per tile, over the whole frame (as a mask per tile means) and, a stronger
// baseline, over each tile's bounding box only. BM_HistogramSpeedup times both in the
// same loop and reports the ratios. Counters: tiles, pixels counted, and how far the
// baseline's histograms are from ours (L1; they differ only in which edge pixels the
// masks take).
#include "Framework/Cycle.h"
#include "Libs/Colour/ColourClassifier.h"
#include "Libs/Colour/HistogramDistance.h"
#include "Representations/Configuration/BackgroundWall.h"
#include "Representations/Infrastructure/Image.h"
#include "Representations/Infrastructure/JointAngles.h"
#include "Representations/Modeling/RobotPose.h"
#include "Representations/Perception/BackgroundTiles.h"
#include "Representations/Perception/TileHistograms.h"
#include "Representations/Perception/TorsoMatrix.h"

#include "Simulator/Renderer.h"
#include "Simulator/Scene.h"
#include "Simulator/World.h"

#include <benchmark/benchmark.h>
#include <opencv2/imgproc.hpp>

#include <chrono>
#include <random>

namespace tessera
{
namespace
{
/** A robot in its own half looking at the opponent side, head straight, upper camera. */
class CompassScene
{
public:
  CompassScene(bool tallWall, bool rendered) : cycle(makeConfig(tallWall), modules())
  {
    Blackboard& b = cycle.blackboard();
    const CameraInfo info = CameraIntrinsics{}.upper;
    b.provide<CameraInfo>() = info;
    b.provide<JointAngles>() = JointAngles{0.f, 0.f, 0.0};
    RobotPose& pose = b.provide<RobotPose>();
    pose.pose = Pose2f(0.2f, -1.5f, 0.5f);
    pose.isValid = true;
    Image& image = b.provide<Image>();
    if(rendered)
    {
      // Robot 1:2 of the lab placed at the pose; the global frame serves as the field frame.
      const Scene scene = loadScene(TESSERA_SOURCE_DIR "/Scenes/Lab2012.json");
      World world(scene, RobotDimensions{});
      const int index = world.findRobot(1, 2);
      world.placeRobot(index, pose.pose);
      const Eigen::Isometry3f ground = Eigen::Translation3f(pose.pose.translation.x(), pose.pose.translation.y(), 0.f) *
                                       Eigen::AngleAxisf(pose.pose.rotation, Eigen::Vector3f::UnitZ());
      b.provide<TorsoMatrix>().pose = ground.inverse() * world.torsoPose(index);
      Renderer renderer(scene, RobotDimensions{});
      renderer.renderCamera(world.cameraPose(index, true), info, world.renderState(), index, image);
    }
    else
    {
      image.resize(640, 480);
      std::mt19937 rng(2012);
      for(std::uint8_t& byte : image.yuyv)
        byte = static_cast<std::uint8_t>(rng());
      b.provide<TorsoMatrix>() = TorsoMatrix{};
    }
    image.camera = CameraId::upper;
    cycle.run();
  }

  Module& module(const std::string& name)
  {
    for(const ModuleGraph::Node& node : cycle.graph().nodes())
      if(node.name == name)
        return *node.module;
    throw std::runtime_error("no module " + name);
  }

  Cycle cycle;

private:
  static Config makeConfig(bool tallWall)
  {
    Config config = Config::fromRoot(TESSERA_SOURCE_DIR "/Config");
    if(tallWall) // two rows and a ceiling: most of the upper half of the image is tiles
      config.setOverride("backgroundWallProvider",
                         {{"rows", {{{"bottom", 0.2}, {"top", 1.2}}, {{"bottom", 1.2}, {"top", 2.2}}}},
                          {"ceiling", {{"enabled", true}, {"bottom", 2.2}, {"top", 3.0}, {"innerScale", 0.7}}}});
    return config;
  }

  static ModulesConfig modules()
  {
    return ModulesConfig{{"Image", "CameraInfo", "JointAngles", "TorsoMatrix", "RobotPose", "BackgroundModel"},
                         {{"FieldDimensions", "ConfigurationDataProvider"},
                          {"RobotDimensions", "ConfigurationDataProvider"},
                          {"CameraCalibration", "ConfigurationDataProvider"},
                          {"BackgroundWall", "BackgroundWallProvider"},
                          {"CameraMatrix", "CameraMatrixProvider"},
                          {"BackgroundTiles", "TileProjector"},
                          {"TileHistograms", "HistogramProvider"}}};
  }
};

/** The baseline: class image over the whole frame, then one masked cv::calcHist per tile. */
struct OpenCvBaseline
{
  ColourClassifier classifier;
  cv::Mat classes = cv::Mat(480, 640, CV_8UC1);
  cv::Mat mask = cv::Mat(480, 640, CV_8UC1);

  void run(const Image& image, const BackgroundTiles& tiles, std::vector<ColourHistogram>& out, bool boundingBoxes)
  {
    for(int y = 0; y < image.height; ++y)
    {
      const std::uint8_t* p = image.yuyv.data() + static_cast<std::size_t>(y) * image.width * 2;
      std::uint8_t* c = classes.ptr<std::uint8_t>(y);
      for(int x = 0; x < image.width; x += 2, p += 4)
      {
        const std::uint8_t code = classifier.chromaCode(p[1], p[3]);
        c[x] = classifier.bin(code, p[0]);
        c[x + 1] = classifier.bin(code, p[2]);
      }
    }
    out.clear();
    const int channels[] = {0};
    const int histSize[] = {static_cast<int>(ColourHistogram::numberOfBins)};
    const float range[] = {0.f, static_cast<float>(ColourHistogram::numberOfBins)};
    const float* ranges[] = {range};
    cv::Mat hist;
    const cv::Rect frame(0, 0, image.width, image.height);
    for(const VisibleTile& tile : tiles.tiles)
    {
      cv::Rect box = frame;
      if(boundingBoxes)
      {
        float x0 = 1e9f, y0 = 1e9f, x1 = -1e9f, y1 = -1e9f;
        for(const Eigen::Vector2f& c : tile.quad)
        {
          x0 = std::min(x0, c.x()), y0 = std::min(y0, c.y()), x1 = std::max(x1, c.x()), y1 = std::max(y1, c.y());
        }
        box = cv::Rect(cv::Point(static_cast<int>(std::floor(x0)), static_cast<int>(std::floor(y0))),
                       cv::Point(static_cast<int>(std::ceil(x1)) + 1, static_cast<int>(std::ceil(y1)) + 1)) &
              frame;
      }
      cv::Mat boxMask = mask(box);
      const cv::Mat boxClasses = classes(box);
      boxMask.setTo(0);
      cv::Point corners[4];
      for(std::size_t k = 0; k < 4; ++k) // 8 fractional bits, like our 1/256-pixel snapping
        corners[k] = cv::Point(static_cast<int>(std::lround((tile.quad[k].x() - 0.5f - box.x) * 256.f)),
                               static_cast<int>(std::lround((tile.quad[k].y() - 0.5f - box.y) * 256.f)));
      cv::fillConvexPoly(boxMask, corners, 4, cv::Scalar(255), cv::LINE_8, 8);
      cv::calcHist(&boxClasses, 1, channels, boxMask, hist, 1, histSize, ranges);
      ColourHistogram h;
      for(int i = 0; i < histSize[0]; ++i)
        h.pixelCount += hist.at<float>(i);
      for(int i = 0; i < histSize[0]; ++i)
        h[static_cast<std::size_t>(i)] = h.pixelCount > 0.f ? hist.at<float>(i) / h.pixelCount : 0.f;
      out.push_back(h);
    }
  }
};

void setCounters(benchmark::State& state, const CompassScene& scene)
{
  const TileHistograms& histograms = scene.cycle.blackboard().get<TileHistograms>();
  double pixels = 0.0;
  for(const ColourHistogram& h : histograms.histograms)
    pixels += h.pixelCount;
  state.counters["tiles"] = static_cast<double>(histograms.histograms.size());
  state.counters["pixels"] = pixels;
}

void BM_HistogramProvider(benchmark::State& state)
{
  CompassScene scene(state.range(0) != 0, state.range(1) != 0);
  Module& provider = scene.module("HistogramProvider");
  for(auto _ : state)
  {
    provider.update();
    benchmark::ClobberMemory();
  }
  setCounters(state, scene);
}
BENCHMARK(BM_HistogramProvider)
    ->ArgNames({"tallWall", "rendered"})
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->Unit(benchmark::kMicrosecond);

void BM_HistogramOpenCvBaseline(benchmark::State& state)
{
  CompassScene scene(state.range(0) != 0, false);
  const Blackboard& b = scene.cycle.blackboard();
  OpenCvBaseline baseline;
  std::vector<ColourHistogram> out;
  for(auto _ : state)
  {
    baseline.run(b.get<Image>(), b.get<BackgroundTiles>(), out, state.range(1) != 0);
    benchmark::ClobberMemory();
  }
  setCounters(state, scene);
  float worst = 0.f;
  const TileHistograms& ours = b.get<TileHistograms>();
  for(std::size_t i = 0; i < out.size(); ++i)
    worst = std::max(worst, l1Distance(out[i], ours.histograms[i]));
  state.counters["maxL1vsOurs"] = worst;
}
BENCHMARK(BM_HistogramOpenCvBaseline)
    ->ArgNames({"tallWall", "boundingBoxes"})
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->Unit(benchmark::kMicrosecond);

/** Ours and both baselines timed frame by frame in one loop, so that load on the machine hits all
 * alike. */
void BM_HistogramSpeedup(benchmark::State& state)
{
  CompassScene scene(state.range(0) != 0, state.range(1) != 0);
  const Blackboard& b = scene.cycle.blackboard();
  Module& provider = scene.module("HistogramProvider");
  OpenCvBaseline baseline;
  std::vector<ColourHistogram> out;
  using Clock = std::chrono::steady_clock;
  Clock::duration ours{}, fullFrame{}, boxes{};
  for(auto _ : state)
  {
    const Clock::time_point t0 = Clock::now();
    provider.update();
    benchmark::ClobberMemory();
    const Clock::time_point t1 = Clock::now();
    baseline.run(b.get<Image>(), b.get<BackgroundTiles>(), out, false);
    benchmark::ClobberMemory();
    const Clock::time_point t2 = Clock::now();
    baseline.run(b.get<Image>(), b.get<BackgroundTiles>(), out, true);
    benchmark::ClobberMemory();
    const Clock::time_point t3 = Clock::now();
    ours += t1 - t0;
    fullFrame += t2 - t1;
    boxes += t3 - t2;
  }
  const double n = static_cast<double>(state.iterations());
  const auto us = [&](Clock::duration d) { return std::chrono::duration<double, std::micro>(d).count() / n; };
  state.counters["oursUs"] = us(ours);
  state.counters["cvFrameUs"] = us(fullFrame);
  state.counters["cvBoxUs"] = us(boxes);
  state.counters["speedupFrame"] = us(fullFrame) / us(ours);
  state.counters["speedupBox"] = us(boxes) / us(ours);
  setCounters(state, scene);
}
BENCHMARK(BM_HistogramSpeedup)
    ->ArgNames({"tallWall", "rendered"})
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->Unit(benchmark::kMillisecond);
} // namespace
} // namespace tessera
