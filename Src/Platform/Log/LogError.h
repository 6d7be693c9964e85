// What reading or writing a log throws: the message names the file and, where it matters,
// the frame and the byte offset.
#pragma once

#include <stdexcept>

namespace tessera
{
class LogError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};
} // namespace tessera
