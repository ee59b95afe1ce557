#include "core/atomic_file.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/status.h"

namespace omniumi::core {

std::string TemporaryBeside(const std::string& path) {
  return path + ".tmp." + std::to_string(::getpid());
}

bool CommitTemporary(const std::string& tmp, const std::string& path, std::string* why) {
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (!ec) return true;
  if (why != nullptr) *why = ec.message();
  std::error_code ignored;
  std::filesystem::remove(tmp, ignored);
  return false;
}

void WriteAtomically(const std::string& path, const std::string& what,
                     const std::function<void(const std::string& tmp)>& write) {
  const std::string tmp = TemporaryBeside(path);
  try {
    write(tmp);
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw;
  }
  std::string why;
  if (!CommitTemporary(tmp, path, &why))
    throw UserError(what + ": cannot write " + path + ": " + why);
}

void WriteFileAtomically(const std::string& path, const std::string& what, std::string_view bytes) {
  WriteAtomically(path, what, [&](const std::string& tmp) {
    std::ofstream os(tmp, std::ios::binary);
    os.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    os.close();
    if (!os) throw UserError(what + ": cannot write " + path);
  });
}

}  // namespace omniumi::core
