// logtool: looks into a log without running anything: its header, its frames and what
// they hold, one representation as JSON, its images as PNG, a range cut into a new log.
#include "Platform/Log/LogFile.h"
#include "Representations/Infrastructure/Image.h"

#include <filesystem>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

using namespace tessera;

namespace
{
const char* usage = "usage: logtool info LOG\n"
                    "       logtool list LOG\n"
                    "       logtool dump LOG FRAME [REPRESENTATION]   (FRAME: 0-based position)\n"
                    "       logtool images LOG DIR [REPRESENTATION]   (default Image; one PNG a frame)\n"
                    "       logtool cut LOG OUT FIRST LAST\n";

/** Binary blobs (pixels) shown by their size, so that a dump stays readable. */
nlohmann::json readable(const nlohmann::json& value)
{
  if(value.is_binary())
    return "<" + std::to_string(value.get_binary().size()) + " bytes>";
  if(value.is_structured())
  {
    nlohmann::json copy = value;
    for(auto& item : copy)
      item = readable(item);
    return copy;
  }
  return value;
}

void info(const LogReader& log)
{
  std::cout << "format version " << log.header().version << ", " << log.frameCount() << " frames\n"
            << "representations: ";
  for(const std::string& name : log.header().representations)
    std::cout << name << " ";
  std::cout << "\nsettings: " << log.header().settings.dump() << "\nrecorded with: " << log.header().recordedWith.dump()
            << "\n";
  if(!log.damage().empty())
    std::cout << "damage: " << log.damage() << "\n";
}
} // namespace

int main(int argc, char** argv)
{
  const std::vector<std::string> args(argv + 1, argv + argc);
  if(args.size() < 2)
  {
    std::cerr << usage;
    return 2;
  }
  try
  {
    const std::string& command = args[0];
    if(command == "cut")
    {
      if(args.size() != 5)
        throw std::invalid_argument(usage);
      std::cout << cutLog(args[1], args[2], std::stoul(args[3]), std::stoul(args[4])) << " frames written to "
                << args[2] << "\n";
      return 0;
    }
    const LogReader log(args[1]);
    if(command == "info")
      info(log);
    else if(command == "list")
      for(std::size_t i = 0; i < log.frameCount(); ++i)
      {
        const LogFrame frame = log.frame(i);
        std::cout << i << ": frame " << frame.frame;
        for(const auto& [name, value] : frame.representations.items())
          std::cout << " " << name << "(" << nlohmann::json::to_msgpack(value).size() << " B)";
        std::cout << "\n";
      }
    else if(command == "dump" && args.size() >= 3)
    {
      const LogFrame frame = log.frame(std::stoul(args[2]));
      const nlohmann::json& value = args.size() >= 4 ? frame.representations.at(args[3]) : frame.representations;
      std::cout << readable(value).dump(2) << "\n";
    }
    else if(command == "images" && args.size() >= 3)
    {
      const std::string name = args.size() >= 4 ? args[3] : "Image";
      std::filesystem::create_directories(args[2]);
      std::size_t written = 0;
      for(std::size_t i = 0; i < log.frameCount(); ++i)
      {
        const LogFrame frame = log.frame(i);
        if(!frame.representations.contains(name))
          continue;
        const Image image = frame.representations[name].get<Image>();
        cv::Mat yuyv(image.height, image.width, CV_8UC2, const_cast<std::uint8_t*>(image.yuyv.data())), bgr;
        cv::cvtColor(yuyv, bgr, cv::COLOR_YUV2BGR_YUYV);
        const std::string file = args[2] + "/" + name + "_" + std::to_string(frame.frame) + ".png";
        if(!cv::imwrite(file, bgr))
          throw std::runtime_error(file + ": cannot be written");
        ++written;
      }
      std::cout << written << " images written to " << args[2] << "\n";
    }
    else
    {
      std::cerr << usage;
      return 2;
    }
    return 0;
  }
  catch(const std::exception& e)
  {
    std::cerr << "logtool: " << e.what() << "\n";
    return 1;
  }
}
