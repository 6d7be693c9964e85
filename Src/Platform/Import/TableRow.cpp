#include "Platform/Import/TableRow.h"

#include "Libs/Math/Angle.h"
#include "Libs/Text/CsvLine.h"

#include <cmath>
#include <cstdio>

namespace tessera
{
namespace
{
std::string format(double value)
{
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}
} // namespace

void TableRow::fail(const std::string& column, const std::string& message) const
{
  throw ImportError(where + ": column '" + column + "' (" + std::to_string(index.at(column) + 1) + "): " + message);
}

double TableRow::number(const std::string& column) const
{
  const std::string& t = text(column);
  if(t.empty())
    fail(column, "empty, expected a number");
  char* end = nullptr;
  const double value = std::strtod(t.c_str(), &end);
  if(end != t.c_str() + t.size())
    fail(column, "'" + t + "' is not a number");
  if(!std::isfinite(value))
    fail(column, "'" + t + "' is not a finite number");
  return value;
}

double TableRow::number(const std::string& column, double low, double high, const std::string& unit) const
{
  const double value = number(column);
  if(value < low || value > high)
    fail(column, text(column) + " is outside " + format(low) + " to " + format(high) + " " + unit);
  return value;
}

bool readTable(std::istream& text, const std::string& name, const TableHeader& header,
               const std::function<void(const TableRow&, int line)>& row)
{
  std::map<std::string, std::size_t> index;
  bool headed = false;
  std::string line;
  for(int number = 1; std::getline(text, line); ++number)
  {
    const std::string where = name + ":" + std::to_string(number);
    const std::size_t first = line.find_first_not_of(" \t\r");
    if(first == std::string::npos || line[first] == '#')
      continue;
    std::vector<std::string> fields;
    try
    {
      fields = splitCsvLine(line);
    }
    catch(const std::invalid_argument& e)
    {
      throw ImportError(where + ": " + e.what());
    }
    if(!headed)
    {
      index = header(fields, where);
      headed = true;
      continue;
    }
    if(fields.size() != index.size())
      throw ImportError(where + ": " + std::to_string(fields.size()) + " fields, but the header names " +
                        std::to_string(index.size()) + " columns");
    row(TableRow(where, fields, index), number);
  }
  if(text.bad())
    throw ImportError(name + ": cannot be read");
  return headed;
}

Pose2f tablePose(double x, double y, double heading, const ImageTableOptions& options)
{
  // A mirror about an axis turns the heading's direction vector with it.
  if(options.flipX)
    x = -x, heading = pi - heading;
  if(options.flipY)
    y = -y, heading = -heading;
  heading += options.headingOffset * (options.degrees ? pi / 180.0 : 1.0);
  return Pose2f(normalizeAngle(static_cast<float>(heading)), static_cast<float>(x), static_cast<float>(y));
}
} // namespace tessera
