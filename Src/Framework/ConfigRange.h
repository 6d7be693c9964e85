// Range checks for the validate() of parameter structs: a value outside its range is a
// ConfigError that names the file and the key.
#pragma once

#include "Framework/ConfigError.h"

#include <string>
#include <string_view>

namespace tessera
{
/** Throws unless low <= value <= high (NaN is outside), naming `file` and `key`. */
inline void requireWithin(std::string_view file, std::string_view key, float value, float low, float high)
{
  if(!(value >= low && value <= high))
    throw ConfigError(std::string(file) + ": '" + std::string(key) + "' must lie in [" + std::to_string(low) + ", " +
                      std::to_string(high) + "], not " + std::to_string(value));
}
} // namespace tessera
