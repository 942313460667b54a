// cpsdrive::base atomic output files: everything is written to "<path>.tmp-<pid>" in the same folder
// (so the rename stays on one file system) and renamed onto <path> by commit(); a write that fails or
// is abandoned (an exception, no commit) removes the temp file, so <path> is either the old file or the
// complete new one, never half of it. Used by the demonstration logs, the PNG writer and every command
// that writes a report file. Header-only: POSIX and the C/C++ standard libraries.
#pragma once

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

namespace cpsdrive::base {

enum class file_sync : unsigned char {
  none,   // rename after fflush: atomic against crashes of this process
  fsync,  // also fsync before the rename: atomic against power loss too (slower)
};

class atomic_file {
 public:
  // Creates the temp file; throws std::runtime_error "<what> '<path>': cannot create ...: <errno text>".
  atomic_file(std::filesystem::path target, std::string what)
      : target_(std::move(target)),
        temp_(target_.string() + ".tmp-" + std::to_string(static_cast<long>(::getpid()))),
        what_(std::move(what)) {
    file_ = std::fopen(temp_.c_str(), "wb");
    if (file_ == nullptr) {
      throw std::runtime_error(what_ + " '" + target_.string() + "': cannot create '" + temp_.string() +
                               "': " + std::strerror(errno));
    }
  }
  atomic_file(const atomic_file&) = delete;
  atomic_file& operator=(const atomic_file&) = delete;
  ~atomic_file() {
    if (file_ != nullptr) std::fclose(file_);
    if (!committed_) std::remove(temp_.c_str());
  }

  std::FILE* get() const { return file_; }
  const std::filesystem::path& target() const { return target_; }

  // Flushes (and fsyncs), closes and renames onto the target; throws std::runtime_error naming the
  // target and the reason (the temp file is removed then). `extra_error` (non-empty) fails the commit
  // with that reason, for writers that detect their own errors (e.g. libpng's).
  void commit(file_sync sync = file_sync::none, const std::string& extra_error = {}) {
    if (!extra_error.empty()) fail(extra_error);
    if (std::ferror(file_) != 0 || std::fflush(file_) != 0) fail(std::strerror(errno));
    if (sync == file_sync::fsync && ::fsync(::fileno(file_)) != 0) fail(std::strerror(errno));
    const int closed = std::fclose(file_);
    file_ = nullptr;
    if (closed != 0) fail(std::strerror(errno));
    if (std::rename(temp_.c_str(), target_.c_str()) != 0) fail(std::strerror(errno));
    committed_ = true;
  }

 private:
  [[noreturn]] void fail(const std::string& reason) {
    if (file_ != nullptr) std::fclose(file_);
    file_ = nullptr;
    std::remove(temp_.c_str());
    throw std::runtime_error(what_ + " '" + target_.string() + "': cannot write: " + reason);
  }

  std::filesystem::path target_;
  std::filesystem::path temp_;
  std::string what_;
  std::FILE* file_ = nullptr;
  bool committed_ = false;
};

// The whole of `text` as the new content of `target`, atomically (see atomic_file).
inline void write_file_atomically(const std::filesystem::path& target, std::string_view text, std::string what,
                                  file_sync sync = file_sync::none) {
  atomic_file out(target, std::move(what));
  if (!text.empty()) std::fwrite(text.data(), 1, text.size(), out.get());
  out.commit(sync);
}

}  // namespace cpsdrive::base
