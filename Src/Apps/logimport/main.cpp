// logimport: a folder of robot camera images with a CSV table of where each was taken
// (Platform/Import/ImageTable.h) into a Tessera log for replay, logtool and compasseval.
#include "Framework/App.h"
#include "Platform/Import/LogImport.h"

#include <iostream>

using namespace tessera;

namespace
{
const char* usage =
    "usage: logimport TABLE.csv --out LOG [--degrees] [--flip-x] [--flip-y] [--heading-offset A]\n"
    "                 [--robot R] [--location L] [--config DIR] [--compression N]\n"
    "Reads the table's images (JPEG, PNG, or raw YUYV named .yuv), converts them to the NAO's YUV422\n"
    "(BT.601 full range) and writes a log a frame an image, with the camera model of the table's NAO\n"
    "version and its pose as the ground truth. Columns (a header line names them, in any order):\n"
    "  image,time,x,y,heading,head_yaw,head_pitch,torso_roll,torso_pitch,camera,nao[,hip_height]\n"
    "  x, y in m on the field (origin at the centre, x towards the opponent goal, y left), heading\n"
    "  counter-clockwise from +x; head_yaw positive left, head_pitch positive down; torso_roll positive\n"
    "  right shoulder down, torso_pitch positive forward; camera upper|lower; nao V4|V5|V6.\n"
    "  --degrees         the table's angles (and --heading-offset) are in degrees, not radians\n"
    "  --flip-x, --flip-y  mirror the positions (and headings) at that axis, for another frame's data\n"
    "  --heading-offset  added to every heading after the flips\n"
    "  --robot           Config/Robots/<R> instead of the NAO version's (V4/V5: Default, V6: V6)\n"
    "  --location        recorded in the log for replay and compasseval (default Default)\n"
    "  --compression     zstd level of the images in the log, 0..19 (default 3; 0 raw)\n";

int import(CommandLine& line)
{
  LogImportSetup setup;
  setup.out = line.value("--out", "");
  setup.options.degrees = line.flag("--degrees");
  setup.options.flipX = line.flag("--flip-x");
  setup.options.flipY = line.flag("--flip-y");
  setup.options.headingOffset = line.number("--heading-offset", 0.0);
  setup.robot = line.value("--robot", "");
  setup.location = line.value("--location", setup.location);
  setup.configRoot = line.value("--config", setup.configRoot.string());
  setup.compressionLevel = line.count("--compression", setup.compressionLevel, 0);
  if(setup.compressionLevel > maxImageCompressionLevel)
    throw CommandLineError("--compression: at most " + std::to_string(maxImageCompressionLevel));
  setup.table = line.positional(1, 1).front();
  if(setup.out.empty())
    throw CommandLineError("--out LOG is missing (see --help)");
  const LogImportResult result = importImageLog(setup);
  std::cout << "logimport: " << result.frames << " images of " << setup.table.string() << " written to "
            << setup.out.string() << " (camera model: Config/Robots/" << result.robot << ")\n";
  return exitSuccess;
}
} // namespace

int main(int argc, char** argv)
{
  return runApp(argc, argv, usage, import);
}
