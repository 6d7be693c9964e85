// When the current frame was taken, and its number since the start.
#pragma once

#include "Framework/Representation.h"

#include <cstdint>

namespace tessera
{
struct FrameInfo
{
  double time = 0.0; // seconds since the platform started
  std::int64_t frame = 0;
};
TESSERA_REPRESENTATION(FrameInfo, time, frame)
} // namespace tessera
