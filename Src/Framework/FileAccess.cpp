#include "Framework/FileAccess.h"

#include <fstream>
#include <stdexcept>
#include <string>
#include <unistd.h>

namespace tessera
{
bool isReadOnly(const std::filesystem::path& path)
{
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  using std::filesystem::perms;
  return !error && std::filesystem::exists(status) &&
         (status.permissions() & (perms::owner_write | perms::group_write | perms::others_write)) == perms::none;
}

void requireWritableFolder(const std::filesystem::path& folder)
{
  if(isReadOnly(folder))
    throw std::runtime_error(folder.string() + ": read-only (no write permission), nothing can be saved there");
  const std::filesystem::path probe = folder / (".write-test-" + std::to_string(::getpid()));
  bool written = false;
  {
    std::ofstream test(probe);
    written = test && (test << "x") && test.flush();
  }
  std::error_code ignored;
  std::filesystem::remove(probe, ignored);
  if(!written)
    throw std::runtime_error(folder.string() + ": cannot be written, nothing can be saved there");
}
} // namespace tessera
