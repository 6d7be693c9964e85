#include "Framework/Validation.h"

#include <cmath>
#include <sstream>

namespace tessera
{
namespace
{
/** As a user would write it: 0.5, -1, 1e+09, nan, inf. */
std::string shown(double value)
{
  std::ostringstream s;
  s << value;
  return s.str();
}

/** Calls `check(key path, number)` for every number in `values`. */
template <typename Check> void forEachNumber(const nlohmann::json& values, const std::string& path, Check check)
{
  if(values.is_number())
    check(path, values.get<double>());
  else if(values.is_object())
    for(const auto& [key, value] : values.items())
      forEachNumber(value, path.empty() ? key : path + "." + key, check);
  else if(values.is_array())
    for(std::size_t i = 0; i < values.size(); ++i)
      forEachNumber(values[i], path + "[" + std::to_string(i) + "]", check);
}
} // namespace

void checkFinite(const std::string& key, double value)
{
  if(!std::isfinite(value))
    throw ValueError(key, "must be a finite number, got " + shown(value));
}

void checkPositive(const std::string& key, double value)
{
  if(!(value > 0.0) || !std::isfinite(value))
    throw ValueError(key, "must be a finite number > 0, got " + shown(value));
}

void checkNonNegative(const std::string& key, double value)
{
  if(!(value >= 0.0) || !std::isfinite(value))
    throw ValueError(key, "must be a finite number >= 0, got " + shown(value));
}

void checkRange(const std::string& key, double value, double low, double high)
{
  if(!(value >= low && value <= high))
    throw ValueError(key, "must lie in [" + shown(low) + ", " + shown(high) + "], got " + shown(value));
}

void checkAtLeast(const std::string& key, long long value, long long least)
{
  if(value < least)
    throw ValueError(key, "must be at least " + std::to_string(least) + ", got " + std::to_string(value));
}

void checkCount(const std::string& key, long long value, long long least, long long most)
{
  if(value < least || value > most)
    throw ValueError(key, "must be an integer in [" + std::to_string(least) + ", " + std::to_string(most) + "], got " +
                              std::to_string(value));
}

void checkNotBelow(const std::string& key, double value, const std::string& boundKey, double bound)
{
  if(!(value >= bound) || !std::isfinite(value))
    throw ValueError(key, "must be a finite number >= '" + boundKey + "' (" + shown(bound) + "), got " + shown(value));
}

void checkAbove(const std::string& key, double value, const std::string& boundKey, double bound)
{
  if(!(value > bound) || !std::isfinite(value))
    throw ValueError(key, "must be a finite number > '" + boundKey + "' (" + shown(bound) + "), got " + shown(value));
}

void checkNumbersFinite(const nlohmann::json& values)
{
  forEachNumber(values, "", checkFinite);
}

void checkNumbersNonNegative(const nlohmann::json& values)
{
  forEachNumber(values, "", checkNonNegative);
}
} // namespace tessera
