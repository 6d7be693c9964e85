// Base64 (RFC 4648, standard alphabet, padded): how report.html carries JPEG images as text.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tessera
{
std::string base64Encode(const std::vector<std::uint8_t>& bytes);
/** The bytes of `text`; nothing if it is not padded base64 of the standard alphabet. */
std::optional<std::vector<std::uint8_t>> base64Decode(std::string_view text);
} // namespace tessera
