// Whether state and reports may be written where they are meant to go. A file or folder
// that nobody may write (chmod a-w) counts as read-only even for root, who could write it
// anyway: whoever froze it meant it to stay as it is.
#pragma once

#include <filesystem>

namespace tessera
{
/** `path` exists and has no write permission for its owner, its group or anyone else. */
bool isReadOnly(const std::filesystem::path& path);

/**
 * Throws std::runtime_error naming `folder` unless a file can be created in it now: it is
 * read-only (see above), on a read-only file system, full or no folder. Call it before
 * long work whose results go there.
 */
void requireWritableFolder(const std::filesystem::path& folder);
} // namespace tessera
