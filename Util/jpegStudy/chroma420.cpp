// A log's images with their chroma averaged over 2 x 2 pixels (4:2:0, as JPEG stores it) and nothing
// else changed: chroma420 IN.log OUT.log
#include "Platform/Log/LogFile.h"
#include "Representations/Infrastructure/Image.h"
using namespace tessera;
int main(int argc, char** argv)
{
  LogReader in(argv[1]);
  LogWriter out(argv[2], in.header());
  for(std::size_t i = 0; i < in.frameCount(); ++i)
  {
    LogFrame f = in.frame(i);
    Image image = f.representations.at("Image").get<Image>();
    const int rowBytes = 2 * image.width;
    for(int y = 0; y + 1 < image.height; y += 2)
      for(int x = 0; x < image.width; x += 2)
        for(const int c : {1, 3}) // U at byte 1, V at byte 3 of each YUYV pair
        {
          std::uint8_t& a = image.yuyv[static_cast<std::size_t>(y * rowBytes + 2 * x + c)];
          std::uint8_t& b = image.yuyv[static_cast<std::size_t>((y + 1) * rowBytes + 2 * x + c)];
          const int mean = (a + b + 1) / 2;
          a = b = static_cast<std::uint8_t>(mean);
        }
    f.representations["Image"] = image;
    out.write(f);
  }
}
