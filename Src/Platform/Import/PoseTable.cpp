#include "Platform/Import/PoseTable.h"

#include "Libs/Math/Angle.h"
#include "Platform/Import/TableRow.h"

#include <algorithm>
#include <cmath>
#include <fstream>

namespace tessera
{
namespace
{
constexpr double fieldLimit = 100.0; // m, as fieldDimensions.json allows

std::map<std::string, std::size_t> readHeader(const std::vector<std::string>& names, const std::string& where)
{
  std::map<std::string, std::size_t> index;
  for(std::size_t i = 0; i < names.size(); ++i)
    if(!index.emplace(names[i], i).second)
      throw ImportError(where + ": column '" + names[i] + "' is named twice (columns " +
                        std::to_string(index[names[i]] + 1) + " and " + std::to_string(i + 1) + ")");
  for(const char* column : {"time", "x", "y", "heading"})
    if(!index.contains(column))
      throw ImportError(where + ": the header has no column '" + std::string(column) +
                        "' (a pose table needs time, x, y and heading; other columns are ignored)");
  return index;
}
} // namespace

std::vector<TimedPose> parsePoseTable(std::istream& text, const std::string& name, const ImageTableOptions& options)
{
  if(!std::isfinite(options.headingOffset))
    throw ImportError(name + ": the heading offset is not a finite number");
  const double unit = options.degrees ? pi / 180.0 : 1.0;
  std::vector<TimedPose> rows;
  const bool headed =
      readTable(text, name, readHeader,
                [&](const TableRow& row, int line)
                {
                  const double time = row.number("time", 0.0, 1e10, "s");
                  if(!rows.empty() && time < rows.back().time)
                    row.fail("time", row.text("time") + " s is before line " + std::to_string(rows.back().line) +
                                         "'s; the rows must be in time order");
                  const double x = row.number("x", -fieldLimit, fieldLimit, "m");
                  const double y = row.number("y", -fieldLimit, fieldLimit, "m");
                  rows.push_back({line, time, tablePose(x, y, row.number("heading") * unit, options)});
                });
  if(!headed)
    throw ImportError(name + ": no header line (a pose table needs the columns time, x, y, heading)");
  if(rows.empty())
    throw ImportError(name + ": the header is followed by no pose");
  return rows;
}

std::vector<TimedPose> readPoseTable(const std::filesystem::path& csv, const ImageTableOptions& options)
{
  std::ifstream stream(csv);
  if(!stream)
    throw ImportError(csv.string() + ": cannot be opened");
  return parsePoseTable(stream, csv.string(), options);
}

std::optional<Pose2f> poseAt(const std::vector<TimedPose>& table, double time, double maxGap)
{
  const auto after =
      std::lower_bound(table.begin(), table.end(), time, [](const TimedPose& row, double t) { return row.time < t; });
  if(after != table.end() && after->time == time)
    return after->pose;
  if(after == table.begin() || after == table.end())
    return std::nullopt;
  const TimedPose& before = *(after - 1);
  if(after->time - before.time > maxGap)
    return std::nullopt;
  const float share = static_cast<float>((time - before.time) / (after->time - before.time));
  const Eigen::Vector2f position =
      before.pose.translation + share * (after->pose.translation - before.pose.translation);
  const float turn = normalizeAngle(after->pose.rotation - before.pose.rotation);
  return Pose2f(normalizeAngle(before.pose.rotation + share * turn), position);
}
} // namespace tessera
