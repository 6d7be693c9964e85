// A camera image as the NAO camera delivers it: YUV422 packed as YUYV (BT.601, full
// range), two pixels sharing one U and one V. Serialized with the pixels as one binary
// blob so that MessagePack logs stay compact.
#pragma once

#include "Framework/Representation.h"
#include "Representations/Infrastructure/CameraInfo.h"

#include <cstdint>
#include <vector>

namespace tessera
{
struct Image
{
  CameraId camera = CameraId::upper;
  int width = 0;  // pixels; even
  int height = 0; // pixels
  double timestamp = 0.0;
  std::vector<std::uint8_t> yuyv; // width * height * 2 bytes

  void resize(int w, int h)
  {
    width = w;
    height = h;
    yuyv.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 2, 0);
  }
  bool empty() const { return yuyv.empty(); }
  std::uint8_t y(int x, int row) const { return yuyv[(static_cast<std::size_t>(row) * width + x) * 2]; }
  std::uint8_t u(int x, int row) const { return yuyv[(static_cast<std::size_t>(row) * width + (x & ~1)) * 2 + 1]; }
  std::uint8_t v(int x, int row) const { return yuyv[(static_cast<std::size_t>(row) * width + (x & ~1)) * 2 + 3]; }
};

inline void to_json(nlohmann::json& j, const Image& image)
{
  j = nlohmann::json{{"camera", image.camera},
                     {"width", image.width},
                     {"height", image.height},
                     {"timestamp", image.timestamp},
                     {"yuyv", nlohmann::json::binary(image.yuyv)}};
}

inline void from_json(const nlohmann::json& j, Image& image)
{
  image.camera = j.at("camera").get<CameraId>();
  image.width = j.at("width").get<int>();
  image.height = j.at("height").get<int>();
  image.timestamp = j.value("timestamp", 0.0);
  image.yuyv = j.at("yuyv").get_binary();
  if(image.yuyv.size() != static_cast<std::size_t>(image.width) * image.height * 2)
    throw std::invalid_argument("Image: yuyv holds " + std::to_string(image.yuyv.size()) + " bytes, expected " +
                                std::to_string(static_cast<std::size_t>(image.width) * image.height * 2));
}
TESSERA_REPRESENTATION_NAME(Image)
} // namespace tessera
