// CRC-32 as zlib, PNG and MCAP compute it (reflected polynomial 0xEDB88320, initial value
// and final XOR 0xFFFFFFFF). Check value: crc32("123456789") == 0xCBF43926.
#pragma once

#include <cstddef>
#include <cstdint>

namespace tessera
{
/** The CRC of `size` bytes continued from `previous` (the CRC of the bytes before them; 0 to start). */
std::uint32_t crc32(const std::uint8_t* data, std::size_t size, std::uint32_t previous = 0);
} // namespace tessera
