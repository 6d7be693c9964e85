// Integers from JSON that fit, strictly. nlohmann's get<int>() casts whatever number it
// finds: 4294967297 becomes 1, -1 becomes 4294967295 in an unsigned field and 2.7 becomes 2.
// integerFromJson reads only a whole number inside the type's range (a float such as 1e3
// counts if it is whole) and says otherwise, as a ValueError the loader names the key of.
#pragma once

#include "Framework/ConfigError.h"

#include <cmath>
#include <concepts>
#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

namespace tessera
{
template <std::integral T>
requires(!std::same_as<T, bool>) T integerFromJson(const nlohmann::json& j)
{
  using Limits = std::numeric_limits<T>;
  const auto outOfRange = [&]()
  {
    return ValueError("", "expected an integer in [" + std::to_string(Limits::min()) + ", " +
                              std::to_string(Limits::max()) + "], got " + j.dump());
  };
  if(j.is_number_unsigned())
  {
    const std::uint64_t value = j.get<std::uint64_t>();
    if(value > static_cast<std::uint64_t>(Limits::max()))
      throw outOfRange();
    return static_cast<T>(value);
  }
  if(j.is_number_integer())
  {
    const std::int64_t value = j.get<std::int64_t>();
    if constexpr(std::is_unsigned_v<T>)
    {
      if(value < 0 || static_cast<std::uint64_t>(value) > static_cast<std::uint64_t>(Limits::max()))
        throw outOfRange();
    }
    else if(value < static_cast<std::int64_t>(Limits::min()) || value > static_cast<std::int64_t>(Limits::max()))
      throw outOfRange();
    return static_cast<T>(value);
  }
  if(j.is_number_float())
  {
    // Compared as doubles: the limits of 64-bit types round up, hence the strict upper bound.
    const double value = j.get<double>();
    if(!(value == std::floor(value) && value >= static_cast<double>(Limits::min()) &&
         value < static_cast<double>(Limits::max()) + 1.0))
      throw outOfRange();
    return static_cast<T>(value);
  }
  return j.get<T>(); // no number: nlohmann's type error
}
} // namespace tessera
