#include "Simulator/YuvConversion.h"

#include "Representations/Infrastructure/Image.h"

namespace tessera
{
void rgbaToYuyv(const std::uint8_t* rgba, int width, int height, int stride, bool bottomUp, Image& image)
{
  if(image.width != width || image.height != height ||
     image.yuyv.size() != static_cast<std::size_t>(width) * height * 2)
    image.resize(width, height);
  for(int row = 0; row < height; ++row)
  {
    const std::uint8_t* in = rgba + static_cast<std::size_t>(bottomUp ? height - 1 - row : row) * stride * 4;
    rgbRowToYuyv(in, width, rgbaLayout, image.yuyv.data() + static_cast<std::size_t>(row) * width * 2);
  }
}
} // namespace tessera
