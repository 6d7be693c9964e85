#include "Framework/AtomicFile.h"

#include <unistd.h>

#include <fstream>
#include <stdexcept>

namespace tessera
{
void writeFileAtomically(const std::filesystem::path& file, const std::string& text)
{
  if(file.has_parent_path())
    std::filesystem::create_directories(file.parent_path());
  std::filesystem::path temporary = file;
  temporary += "." + std::to_string(getpid()) + ".tmp"; // a process's own: two writers never share one
  {
    std::ofstream out(temporary, std::ios::binary);
    out << text;
    if(!out.flush())
      throw std::runtime_error(file.string() + ": cannot be written");
  }
  std::error_code error;
  std::filesystem::rename(temporary, file, error);
  if(error)
  {
    std::filesystem::remove(temporary, error);
    throw std::runtime_error(file.string() + ": cannot be written (" + error.message() + ")");
  }
}
} // namespace tessera
