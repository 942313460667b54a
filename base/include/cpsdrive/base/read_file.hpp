// cpsdrive::base read a whole file for a parser, refusing what is not a readable regular file with a
// message that names it: "<what>: cannot open", "<what>: is a directory", "<what>: larger than N bytes".
// Header-only; the C++ library only.
#pragma once

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

namespace cpsdrive::base {

inline std::string read_file(const std::filesystem::path& path, const std::string& what,
                             std::size_t max_bytes = std::size_t{1} << 34) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw std::runtime_error(what + ": is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(what + ": cannot open");
  std::string bytes;
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    bytes.append(chunk, static_cast<std::size_t>(in.gcount()));
    if (bytes.size() > max_bytes)
      throw std::runtime_error(what + ": larger than " + std::to_string(max_bytes) + " bytes");
  }
  if (in.bad()) throw std::runtime_error(what + ": read error");
  return bytes;
}

}  // namespace cpsdrive::base
