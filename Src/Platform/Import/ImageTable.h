// The table that goes with a folder of robot camera images: one CSV line an image, saying
// where the robot stood and how it held its head when it took it. Its columns, named in a
// header line in any order (README, "Importing camera images"):
//   image        the file, relative to the CSV's folder (JPEG, PNG or raw YUYV .yuv)
//   time         s, when it was taken
//   x, y         m, the robot on the field: origin at the centre, x towards the opponent goal, y left
//   heading      the robot's body orientation, counter-clockwise from +x
//   head_yaw     positive left;  head_pitch  positive down (the NAO's joint conventions)
//   torso_roll   positive: right shoulder down; torso_pitch  positive: leaning forward (the IMU's)
//   camera       upper or lower
//   nao          V4, V5 or V6: which camera model (Config/Robots/<model>/cameraIntrinsics.json)
//   hip_height   (optional) m, the hip centre above the ground; absent: from straight legs
// Angles in radians, or degrees with ImageTableOptions::degrees. Lines that start with '#'
// and blank lines are skipped. Motion-capture systems have frames of their own: the options
// flip an axis and turn the heading, in that order.
#pragma once

#include "Framework/EnumNames.h"
#include "Libs/Math/Pose2f.h"
#include "Representations/Infrastructure/CameraInfo.h"

#include <filesystem>
#include <istream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace tessera
{
/** A malformed table or an image that cannot be read: the message names the file and line or column. */
class ImportError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

enum class NaoVersion
{
  v4,
  v5,
  v6
};
TESSERA_ENUM(NaoVersion, {NaoVersion::v4, "V4"}, {NaoVersion::v5, "V5"}, {NaoVersion::v6, "V6"})

/** The folder of Config/Robots with a NAO version's cameras and mounts: V4 and V5 share the MT9M114 head. */
std::string cameraModelRobot(NaoVersion version);

struct ImageTableOptions
{
  bool degrees = false;     // the table's angles (and headingOffset) are in degrees
  bool flipX = false;       // x -> -x (a mirror: the heading h -> pi - h)
  bool flipY = false;       // y -> -y (the heading h -> -h)
  double headingOffset = 0; // added to the heading after the flips
};

struct ImageRow
{
  int line = 0;                // in the table, 1-based
  std::filesystem::path image; // relative ones resolved against the table's folder
  double time = 0.0;           // s
  Pose2f pose;                 // field frame, the options applied
  float headYaw = 0.f, headPitch = 0.f, torsoRoll = 0.f, torsoPitch = 0.f; // rad
  CameraId camera = CameraId::upper;
  NaoVersion nao = NaoVersion::v5;
  std::optional<float> hipHeight; // m
};

/** The rows of the table in `csv`; an error names the file, the line and the column. */
std::vector<ImageRow> readImageTable(const std::filesystem::path& csv, const ImageTableOptions& options = {});
/** The same from a stream: `name` in messages, image paths relative to `folder`. */
std::vector<ImageRow> parseImageTable(std::istream& text, const std::string& name, const std::filesystem::path& folder,
                                      const ImageTableOptions& options = {});

/** The header line a writer of such tables starts with (all columns, hip_height included). */
std::string imageTableHeader();
/** A row as the header orders it, radians, numbers exact to a float; `image` as written in the table. */
std::string imageTableLine(const ImageRow& row, const std::string& image);
} // namespace tessera
