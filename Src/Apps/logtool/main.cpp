// logtool: looks into a log without running anything: its header, its frames and what
// they hold, one representation as JSON, its images as PNG, a range cut into a new log, the
// whole log as MCAP for Foxglove or Lichtblick.
#include "Framework/App.h"
#include "Libs/Colour/FullRangeYuv.h"
#include "Platform/Log/LogFile.h"
#include "Platform/Log/McapExport.h"
#include "Representations/Infrastructure/Image.h"

#include <filesystem>
#include <iostream>
#include <map>
#include <opencv2/imgcodecs.hpp>

using namespace tessera;

namespace
{
const char* usage = "usage: logtool info LOG\n"
                    "       logtool list LOG\n"
                    "       logtool dump LOG FRAME [REPRESENTATION]   (FRAME: 0-based position)\n"
                    "       logtool images LOG DIR [REPRESENTATION]   (default Image; one PNG a frame)\n"
                    "       logtool cut LOG OUT FIRST LAST [--level N]   (OUT in the current format, so this also\n"
                    "                                converts an old log; N: zstd level of the images, 0..19,\n"
                    "                                default 3; 0 stores them raw)\n"
                    "       logtool mcap LOG OUT.mcap   (every representation a channel; opens in Foxglove)\n";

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
  const double megabytes = static_cast<double>(log.fileSize()) / 1e6;
  std::cout << "format version " << log.header().version << ", " << log.frameCount() << " frames, " << megabytes
            << " MB (" << (log.frameCount() ? 1e3 * megabytes / static_cast<double>(log.frameCount()) : 0.0)
            << " kB a frame)\n"
            << "representations: ";
  for(const std::string& name : log.header().representations)
    std::cout << name << " ";
  std::cout << "\nsettings: " << log.header().settings.dump() << "\nrecorded with: " << log.header().recordedWith.dump()
            << "\n";
  if(!log.damage().empty())
    std::cout << "damage: " << log.damage() << "\n";
}

void list(const LogReader& log)
{
  for(std::size_t i = 0; i < log.frameCount(); ++i)
  {
    const LogFrame frame = log.frame(i);
    std::cout << i << ": frame " << frame.frame;
    for(const auto& [name, value] : frame.representations.items())
      std::cout << " " << name << "(" << nlohmann::json::to_msgpack(value).size() << " B)";
    std::cout << "\n";
  }
}

/** Representation `name` of `frame`; an error saying what the frame holds if it holds no such thing. */
const nlohmann::json& representation(const LogFrame& frame, const std::string& name)
{
  if(frame.representations.contains(name))
    return frame.representations[name];
  std::string held;
  for(const auto& item : frame.representations.items())
    held += " " + item.key();
  throw std::invalid_argument("frame " + std::to_string(frame.frame) + " holds no " + name + " (it holds:" + held +
                              ")");
}

/** The frames' images as PNG, converted from YUV as the camera (and the simulator) encodes them. */
void writeImages(const LogReader& log, const std::string& directory, const std::string& name)
{
  std::filesystem::create_directories(directory);
  std::size_t written = 0;
  for(std::size_t i = 0; i < log.frameCount(); ++i)
  {
    const LogFrame frame = log.frame(i);
    if(!frame.representations.contains(name))
      continue;
    const Image image = frame.representations[name].get<Image>();
    cv::Mat bgr(image.height, image.width, CV_8UC3);
    yuyvToBgr(image.yuyv.data(), image.width, image.height, bgr.data);
    const std::string file = directory + "/" + name + "_" + std::to_string(frame.frame) + ".png";
    if(!cv::imwrite(file, bgr))
      throw std::runtime_error(file + ": cannot be written");
    ++written;
  }
  std::cout << written << " images written to " << directory << "\n";
}

int inspect(CommandLine& line)
{
  // Each command's arguments, the command and the log included: the fewest and the most.
  const std::map<std::string, std::pair<std::size_t, std::size_t>> arguments = {
      {"info", {2, 2}}, {"list", {2, 2}}, {"dump", {3, 4}}, {"images", {3, 4}}, {"cut", {5, 5}}, {"mcap", {3, 3}}};
  const int level = line.count("--level", defaultImageCompressionLevel, 0);
  const std::vector<std::string> args = line.positional(2, 5);
  const std::string& command = args[0];
  const auto known = arguments.find(command);
  if(known == arguments.end())
    throw CommandLineError("unknown command '" + command + "' (see --help)");
  if(args.size() < known->second.first || args.size() > known->second.second)
    throw CommandLineError("logtool " + command + ": wrong number of arguments (see --help)");
  if(command == "cut" || command == "mcap")
    refuseToOverwrite(args[1], args[2]);
  if(command == "cut")
  {
    const auto first = static_cast<std::size_t>(toCount("FIRST", args[3]));
    const auto last = static_cast<std::size_t>(toCount("LAST", args[4]));
    std::cout << cutLog(args[1], args[2], first, last, level) << " frames written to " << args[2] << "\n";
    return exitSuccess;
  }
  const std::size_t frameIndex = command == "dump" ? static_cast<std::size_t>(toCount("FRAME", args[2])) : 0;
  const LogReader log(args[1]);
  if(command == "info")
    info(log);
  else if(command == "list")
    list(log);
  else if(command == "dump")
  {
    const LogFrame frame = log.frame(frameIndex);
    const nlohmann::json& value = args.size() == 4 ? representation(frame, args[3]) : frame.representations;
    std::cout << readable(value).dump(2) << "\n";
  }
  else if(command == "mcap")
  {
    std::cout << exportLog(log, args[2]) << " messages written to " << args[2] << "\n";
    if(!log.damage().empty())
      std::cerr << "logtool: " << log.damage() << "; the frames before it are in " << args[2] << "\n";
  }
  else
    writeImages(log, args[2], args.size() == 4 ? args[3] : "Image");
  return exitSuccess;
}
} // namespace

int main(int argc, char** argv)
{
  return runApp(argc, argv, usage, inspect);
}
