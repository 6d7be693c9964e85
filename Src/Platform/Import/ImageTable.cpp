#include "Platform/Import/ImageTable.h"

#include "Libs/Math/Angle.h"
#include "Libs/Text/CsvLine.h"
#include "Platform/Import/TableRow.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>

namespace tessera
{
namespace
{
// The columns in the order a writer puts them; all but the last are required.
constexpr std::array<const char*, 12> columns = {"image",       "time",     "x",          "y",
                                                 "heading",     "head_yaw", "head_pitch", "torso_roll",
                                                 "torso_pitch", "camera",   "nao",        "hip_height"};
constexpr std::size_t requiredColumns = columns.size() - 1;

// The NAO's head joint limits (its documentation: yaw +-119.5 deg, pitch -38.5 to 29.5 deg),
// and a torso tilted beyond 90 deg is a robot lying down, whose camera shows no background.
constexpr double headYawLimit = 2.0857, headPitchLow = -0.6720, headPitchHigh = 0.5149, tiltLimit = pi / 2;
constexpr double fieldLimit = 100.0; // m, as fieldDimensions.json allows

std::string joined()
{
  std::string list;
  for(const char* c : columns)
    list += (list.empty() ? "" : ", ") + std::string(c);
  return list;
}

std::map<std::string, std::size_t> readHeader(const std::vector<std::string>& names, const std::string& where)
{
  std::map<std::string, std::size_t> index;
  for(std::size_t i = 0; i < names.size(); ++i)
  {
    bool known = false;
    for(const char* c : columns)
      known = known || names[i] == c;
    if(!known)
      throw ImportError(where + ": column " + std::to_string(i + 1) + " '" + names[i] +
                        "' is not a column of an image table (" + joined() + ")");
    if(!index.emplace(names[i], i).second)
      throw ImportError(where + ": column '" + names[i] + "' is named twice (columns " +
                        std::to_string(index[names[i]] + 1) + " and " + std::to_string(i + 1) + ")");
  }
  for(std::size_t i = 0; i < requiredColumns; ++i)
    if(!index.contains(columns[i]))
      throw ImportError(where + ": the header has no column '" + std::string(columns[i]) + "' (required: " + joined() +
                        "; hip_height optional)");
  return index;
}

ImageRow readRow(const TableRow& row, int line, const std::filesystem::path& folder, const ImageTableOptions& options)
{
  const double unit = options.degrees ? pi / 180.0 : 1.0;
  const std::string angleUnit = options.degrees ? "deg" : "rad";
  ImageRow r;
  r.line = line;
  if(row.text("image").empty())
    row.fail("image", "empty, expected an image file");
  r.image = std::filesystem::path(row.text("image"));
  if(r.image.is_relative())
    r.image = folder / r.image;
  r.time = row.number("time", 0.0, 1e9, "s");
  const double x = row.number("x", -fieldLimit, fieldLimit, "m"), y = row.number("y", -fieldLimit, fieldLimit, "m");
  const double heading = row.number("heading") * unit;
  r.headYaw = static_cast<float>(row.number("head_yaw", -headYawLimit / unit, headYawLimit / unit, angleUnit) * unit);
  r.headPitch =
      static_cast<float>(row.number("head_pitch", headPitchLow / unit, headPitchHigh / unit, angleUnit) * unit);
  r.torsoRoll = static_cast<float>(row.number("torso_roll", -tiltLimit / unit, tiltLimit / unit, angleUnit) * unit);
  r.torsoPitch = static_cast<float>(row.number("torso_pitch", -tiltLimit / unit, tiltLimit / unit, angleUnit) * unit);
  r.camera = row.name<CameraId>("camera");
  r.nao = row.name<NaoVersion>("nao");
  if(row.has("hip_height") && !row.text("hip_height").empty())
    r.hipHeight = static_cast<float>(row.number("hip_height", 0.01, 1.0, "m"));
  r.pose = tablePose(x, y, heading, options);
  return r;
}
} // namespace

std::string cameraModelRobot(NaoVersion version)
{
  return version == NaoVersion::v6 ? "V6" : "Default";
}

std::vector<ImageRow> parseImageTable(std::istream& text, const std::string& name, const std::filesystem::path& folder,
                                      const ImageTableOptions& options)
{
  if(!std::isfinite(options.headingOffset))
    throw ImportError(name + ": the heading offset is not a finite number");
  std::vector<ImageRow> rows;
  const bool headed =
      readTable(text, name, readHeader,
                [&](const TableRow& row, int line) { rows.push_back(readRow(row, line, folder, options)); });
  if(!headed)
    throw ImportError(name + ": no header line (expected the columns " + joined() + ")");
  if(rows.empty())
    throw ImportError(name + ": the header is followed by no image");
  return rows;
}

std::vector<ImageRow> readImageTable(const std::filesystem::path& csv, const ImageTableOptions& options)
{
  std::ifstream stream(csv);
  if(!stream)
    throw ImportError(csv.string() + ": cannot be opened");
  return parseImageTable(stream, csv.string(), csv.parent_path(), options);
}

std::string imageTableHeader()
{
  std::string header;
  for(const char* c : columns)
    header += (header.empty() ? "" : ",") + std::string(c);
  return header;
}

std::string imageTableLine(const ImageRow& row, const std::string& image)
{
  // %.9g: a float comes back exactly, %.17g a double.
  char numbers[512];
  std::snprintf(numbers, sizeof numbers, "%.17g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g", row.time, row.pose.translation.x(),
                row.pose.translation.y(), row.pose.rotation, row.headYaw, row.headPitch, row.torsoRoll, row.torsoPitch);
  std::string line = csvField(image) + "," + numbers + "," + enumName(row.camera) + "," + enumName(row.nao) + ",";
  if(row.hipHeight)
  {
    char height[32];
    std::snprintf(height, sizeof height, "%.9g", *row.hipHeight);
    line += height;
  }
  return line;
}
} // namespace tessera
