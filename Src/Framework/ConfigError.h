// The one exception type for bad configuration: the message names the file, the line or
// the key, and the modules or representations involved.
#pragma once

#include <stdexcept>
#include <string>

namespace tessera
{
class ConfigError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};
} // namespace tessera
