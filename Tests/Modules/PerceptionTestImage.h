// For the perception modules' tests on painted images: a 640 x 480 YUV422 image painted
// with the simulator's colours (rectangles, or by the ground point each pixel sees), a
// horizontal camera 0.5 m over the ground with a focal length of exactly 500 pixels, so
// that row y (pixel centre y + 0.5) sees the ground 0.5 * 500 / (y + 0.5 - 240) m ahead,
// and a Cycle that runs the perception on them with the 2012 field of Config/.
#pragma once

#include "Framework/Cycle.h"
#include "Representations/Infrastructure/CameraInfo.h"
#include "Representations/Infrastructure/Image.h"
#include "Representations/Perception/CameraMatrix.h"
#include "Tools/Geometry/Projection.h"

#include <Eigen/Geometry>
#include <cmath>
#include <functional>
#include <map>
#include <string>

namespace tessera::perceptiontest
{
struct Yuv
{
  std::uint8_t y, u, v;
};
// The renderer's colours in BT.601 full range (carpet unlit; posts and ball fully lit).
constexpr Yuv green{93, 102, 91}, white{237, 128, 128}, yellow{145, 57, 150}, orange{151, 43, 202}, grey{128, 128, 128};

constexpr float focalLength = 500.f, cameraHeight = 0.5f;

inline CameraInfo cameraInfo()
{
  CameraInfo info;
  info.openingAngleWidth = 2.f * std::atan(320.f / focalLength);
  info.openingAngleHeight = 2.f * std::atan(240.f / focalLength);
  return info;
}

inline CameraMatrix cameraMatrix()
{
  CameraMatrix matrix;
  matrix.pose = Eigen::Translation3f(0.f, 0.f, cameraHeight);
  matrix.isValid = true;
  return matrix;
}

/** The ground distance ahead that image row y's pixel centres see (below the horizon at 240). */
inline float groundDistance(float y)
{
  return cameraHeight * focalLength / (y + 0.5f - 240.f);
}

struct Painter
{
  Image image;
  Painter(Yuv background = grey)
  {
    image.resize(640, 480);
    rect(0, 0, 639, 479, background);
  }
  /** Pixels x0..x1, y0..y1 (inclusive); keep x0 even and x1 odd so no pixel pair mixes two colours. */
  void rect(int x0, int y0, int x1, int y1, Yuv c)
  {
    for(int y = std::max(0, y0); y <= std::min(479, y1); ++y)
      for(int x = std::max(0, x0); x <= std::min(639, x1); ++x)
      {
        std::uint8_t* p = &image.yuyv[(static_cast<std::size_t>(y) * 640 + x) * 2];
        p[0] = c.y;
        p[(x & 1) ? -1 : 1] = c.u;
        p[(x & 1) ? 1 : 3] = c.v;
      }
  }
  /** Each pixel pair below the horizon gets the colour of the ground point its left pixel's centre sees. */
  void ground(const std::function<Yuv(const Eigen::Vector2f&)>& colourAt)
  {
    for(int y = 240; y < 480; ++y)
      for(int x = 0; x < 640; x += 2)
        if(const auto g = imageToGround({static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f}, cameraMatrix(),
                                        cameraInfo()))
          rect(x, y, x + 1, y, colourAt(*g));
  }
};

using Providers = std::map<std::string, std::string>; // representation -> module

/** A cycle with the perception modules named in `providers` (plus the colour table and the 2012 field). */
struct PerceptionCycle
{
  explicit PerceptionCycle(Providers providers, const std::map<std::string, nlohmann::json>& overrides = {})
      : cycle(config(overrides), modules(std::move(providers)))
  {
  }

  static Config config(const std::map<std::string, nlohmann::json>& overrides)
  {
    Config c = Config::fromRoot(TESSERA_SOURCE_DIR "/Config");
    for(const auto& [name, value] : overrides)
      c.setOverride(name, value);
    return c;
  }

  static ModulesConfig modules(Providers providers)
  {
    providers.emplace("FieldDimensions", "ConfigurationDataProvider");
    providers.emplace("ColourTable", "ColourTableProvider");
    return ModulesConfig{{"Image", "CameraInfo", "CameraMatrix"}, std::move(providers)};
  }

  void run(const Image& image)
  {
    cycle.blackboard().provide<Image>() = image;
    cycle.blackboard().provide<CameraInfo>() = cameraInfo();
    cycle.blackboard().provide<CameraMatrix>() = cameraMatrix();
    cycle.run();
  }

  template <typename T> const T& get() const { return cycle.blackboard().get<T>(); }

  Cycle cycle;
};
} // namespace tessera::perceptiontest
