// One line of a CSV file as RFC 4180 writes its fields: split at commas; a field in double
// quotes may hold commas, and "" stands for a quote inside it. Spaces around a field are
// dropped, so that hand-written tables may align their columns.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace tessera
{
/**
 * The fields of `line` (without its line break; a trailing '\r' is dropped). A quote left open
 * or text after a closing quote throws std::invalid_argument saying at which character (1-based).
 */
std::vector<std::string> splitCsvLine(std::string_view line);

/** `field` as a CSV field: quoted if it holds a comma, a quote or leading or trailing spaces. */
std::string csvField(const std::string& field);
} // namespace tessera
