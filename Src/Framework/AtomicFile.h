// Saved state written atomically: the text goes to a temporary file beside the target, which is
// then renamed over it, so that a reader (or a run killed half-way) sees the old file or the
// new one, never a part.
#pragma once

#include <filesystem>
#include <string>

namespace tessera
{
/** Writes `text` to `file` atomically (creating its folder); an error names the file. */
void writeFileAtomically(const std::filesystem::path& file, const std::string& text);
} // namespace tessera
