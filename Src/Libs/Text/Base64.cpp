#include "Libs/Text/Base64.h"

#include <algorithm>

namespace tessera
{
namespace
{
constexpr char alphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

int valueOf(char c)
{
  if(c >= 'A' && c <= 'Z')
    return c - 'A';
  if(c >= 'a' && c <= 'z')
    return c - 'a' + 26;
  if(c >= '0' && c <= '9')
    return c - '0' + 52;
  return c == '+' ? 62 : c == '/' ? 63 : -1;
}
} // namespace

std::string base64Encode(const std::vector<std::uint8_t>& bytes)
{
  std::string text;
  text.reserve((bytes.size() + 2) / 3 * 4);
  for(std::size_t i = 0; i < bytes.size(); i += 3)
  {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t group = static_cast<std::uint32_t>(bytes[i]) << 16;
    if(n > 1)
      group |= static_cast<std::uint32_t>(bytes[i + 1]) << 8;
    if(n > 2)
      group |= bytes[i + 2];
    for(std::size_t k = 0; k < 4; ++k)
      text += k <= n ? alphabet[(group >> (18 - 6 * k)) & 63] : '=';
  }
  return text;
}

std::optional<std::vector<std::uint8_t>> base64Decode(std::string_view text)
{
  if(text.size() % 4 != 0)
    return std::nullopt;
  std::vector<std::uint8_t> bytes;
  bytes.reserve(text.size() / 4 * 3);
  for(std::size_t i = 0; i < text.size(); i += 4)
  {
    const bool last = i + 4 == text.size();
    const std::size_t padding = !last || text[i + 3] != '=' ? 0 : text[i + 2] == '=' ? 2 : 1;
    std::uint32_t group = 0;
    for(std::size_t k = 0; k < 4; ++k)
    {
      const int v = k >= 4 - padding ? 0 : valueOf(text[i + k]);
      if(v < 0)
        return std::nullopt;
      group = group << 6 | static_cast<std::uint32_t>(v);
    }
    for(std::size_t k = 0; k < 3 - padding; ++k)
      bytes.push_back(static_cast<std::uint8_t>(group >> (16 - 8 * k)));
  }
  return bytes;
}
} // namespace tessera
