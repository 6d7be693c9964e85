#include "Libs/Mcap/Crc32.h"

#include <array>

namespace tessera
{
namespace
{
constexpr std::array<std::uint32_t, 256> table = []
{
  std::array<std::uint32_t, 256> t{};
  for(std::uint32_t i = 0; i < 256; ++i)
  {
    std::uint32_t c = i;
    for(int bit = 0; bit < 8; ++bit)
      c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    t[i] = c;
  }
  return t;
}();
} // namespace

std::uint32_t crc32(const std::uint8_t* data, std::size_t size, std::uint32_t previous)
{
  std::uint32_t c = ~previous;
  for(std::size_t i = 0; i < size; ++i)
    c = table[(c ^ data[i]) & 0xFFu] ^ (c >> 8);
  return ~c;
}
} // namespace tessera
