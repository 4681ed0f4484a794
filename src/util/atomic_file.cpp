#include "util/atomic_file.hpp"

#include <unistd.h>

#include <fstream>
#include <stdexcept>

namespace thermosed {

std::filesystem::path temporarySibling(const std::filesystem::path& path) {
  // Keep the extension last so that writers choosing a format by suffix still work.
  std::string name = ".";
  name += path.stem().string();
  name += ".tmp";
  name += std::to_string(::getpid());
  name += path.extension().string();
  std::filesystem::path tmp = path;
  tmp.replace_filename(name);
  return tmp;
}

void commitTemporary(const std::filesystem::path& tmp, const std::filesystem::path& path) {
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error("cannot rename " + tmp.string() + " to " + path.string());
  }
}

void writeFileAtomically(const std::filesystem::path& path, const std::string& contents) {
  const auto tmp = temporarySibling(path);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + path.string());
    out << contents;
    out.flush();
    if (!out) {
      out.close();
      std::filesystem::remove(tmp);
      throw std::runtime_error("write failed for " + path.string());
    }
  }
  commitTemporary(tmp, path);
}

}  // namespace thermosed
