// cpsdrive::base atomic output files: a regular file is written to "<path>.tmp-<pid>" in the same folder
// (so the rename stays on one file system) and renamed onto <path> by commit(); a write that fails or
// is abandoned (an exception, no commit, disk full, SIGINT/SIGTERM) removes the temp file, so <path> is
// either the old file or the complete new one, never half of it. Used by the demonstration logs, the
// PNG writer and every command that writes a report file. Header-only: POSIX and the C/C++ libraries.
//
// What the target may be (the rule every command follows, docs/cli.md):
// - a regular file, or nothing yet: temp file + rename. An existing file keeps its permission bits
//   (and, where the process may, its owner): replacing a 0600 file never makes it world-readable.
// - a symlink: followed. The file it points to is replaced the same way and the link stays a link.
// - a character device, FIFO or socket (/dev/null, /dev/stdout, a named pipe): written directly, as a
//   shell redirection would. There is nothing to replace, and renaming onto /dev/null would put a
//   regular file in its place.
// - a directory or a block device: refused, naming the path, before anything is written.
#pragma once

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include "cpsdrive/base/temp_file_cleanup.hpp"

namespace cpsdrive::base {

enum class file_sync : unsigned char {
  none,   // rename after fflush: atomic against crashes of this process
  fsync,  // also fsync before the rename: atomic against power loss too (slower)
};

class atomic_file {
 public:
  // Opens the temp file (or the device); throws std::runtime_error "<what> '<path>': <reason>".
  atomic_file(std::filesystem::path target, std::string what)
      : target_(std::move(target)), what_(std::move(what)) {
    namespace fs = std::filesystem;
    // The path to write: the target, or the file a symlink at the target leads to.
    // Links are followed one by one (a dangling link's file is created where it points), at most 40
    // deep as the kernel does, so a loop is an error rather than a hang.
    fs::path dest = target_;
    std::error_code ec;
    for (int depth = 0; fs::is_symlink(fs::symlink_status(dest, ec)); ++depth) {
      if (depth == 40) refuse("too many levels of symbolic links");
      const fs::path next = fs::read_symlink(dest, ec);
      if (ec) refuse("cannot follow the symlink: " + ec.message());
      dest = next.is_absolute() ? next : dest.parent_path() / next;
    }
    struct stat st {};
    const bool exists = ::stat(dest.c_str(), &st) == 0;
    if (exists && S_ISDIR(st.st_mode)) refuse("is a directory");
    if (exists && S_ISBLK(st.st_mode)) refuse("is a block device (refused: not an output file)");
    if (exists && !S_ISREG(st.st_mode)) {
      // A character device, FIFO or socket: written in place (O_APPEND is harmless for them).
      file_ = std::fopen(dest.c_str(), "ab");
      if (file_ == nullptr) refuse(std::string("cannot open: ") + std::strerror(errno));
      direct_ = true;
      return;
    }
    if (exists) {
      keep_mode_ = st.st_mode & 07777;
      keep_uid_ = st.st_uid;
      keep_gid_ = st.st_gid;
      replaces_ = true;
    }
    dest_ = dest;
    temp_ = dest.string() + ".tmp-" + std::to_string(static_cast<long>(::getpid()));
    // O_EXCL: never write through a file (or a planted symlink) that is already at the temp path.
    ::unlink(temp_.c_str());  // a leftover of an earlier run of a process with the same pid
    const int fd = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0) {
      throw std::runtime_error(what_ + " '" + target_.string() + "': cannot create '" + temp_.string() +
                               "': " + std::strerror(errno));
    }
    slot_ = register_temp_file(temp_.c_str());
    file_ = ::fdopen(fd, "wb");
    if (file_ == nullptr) {
      const int err = errno;
      ::close(fd);
      remove_temp();
      refuse(std::string("cannot open: ") + std::strerror(err));
    }
  }
  atomic_file(const atomic_file&) = delete;
  atomic_file& operator=(const atomic_file&) = delete;
  ~atomic_file() {
    if (file_ != nullptr) std::fclose(file_);
    if (!committed_ && !direct_) remove_temp();
  }

  std::FILE* get() const { return file_; }
  const std::filesystem::path& target() const { return target_; }
  // True when the target is a device or FIFO written in place (no temp file, no rename).
  bool direct() const { return direct_; }

  // Flushes (and fsyncs), closes and renames onto the target; throws std::runtime_error naming the
  // target and the reason (the temp file is removed then). `extra_error` (non-empty) fails the commit
  // with that reason, for writers that detect their own errors (e.g. libpng's).
  void commit(file_sync sync = file_sync::none, const std::string& extra_error = {}) {
    if (!extra_error.empty()) fail(extra_error);
    if (std::ferror(file_) != 0) fail("write error");
    if (std::fflush(file_) != 0) fail(std::strerror(errno));
    if (!direct_) {
      const int fd = ::fileno(file_);
      if (sync == file_sync::fsync && ::fsync(fd) != 0) fail(std::strerror(errno));
      if (replaces_) {
        // Owner first: chown clears the set-id bits that fchmod then puts back. Only root may give a
        // file away, so a failing fchown of someone else's file is not an error; the mode always is.
        if (::fchown(fd, keep_uid_, keep_gid_) != 0 && errno != EPERM) fail(std::strerror(errno));
        if (::fchmod(fd, keep_mode_) != 0) fail(std::strerror(errno));
      }
    }
    const int closed = std::fclose(file_);
    file_ = nullptr;
    if (closed != 0) fail(std::strerror(errno));
    if (!direct_ && std::rename(temp_.c_str(), dest_.c_str()) != 0) fail(std::strerror(errno));
    committed_ = true;
    unregister_temp_file(slot_);
  }

 private:
  [[noreturn]] void refuse(const std::string& reason) const {
    throw std::runtime_error(what_ + " '" + target_.string() + "': " + reason);
  }

  [[noreturn]] void fail(const std::string& reason) {
    if (file_ != nullptr) std::fclose(file_);
    file_ = nullptr;
    if (!direct_) remove_temp();
    throw std::runtime_error(what_ + " '" + target_.string() + "': cannot write: " + reason);
  }

  void remove_temp() {
    ::unlink(temp_.c_str());
    unregister_temp_file(slot_);
    slot_ = temp_file_slots;
  }

  std::filesystem::path target_;
  std::filesystem::path dest_;  // the regular file the rename replaces (the symlink's end, if any)
  std::filesystem::path temp_;
  std::string what_;
  std::FILE* file_ = nullptr;
  std::size_t slot_ = temp_file_slots;
  bool direct_ = false;
  bool replaces_ = false;
  mode_t keep_mode_ = 0;
  uid_t keep_uid_ = 0;
  gid_t keep_gid_ = 0;
  bool committed_ = false;
};

// The whole of `text` as the new content of `target`, atomically (see atomic_file).
inline void write_file_atomically(const std::filesystem::path& target, std::string_view text,
                                  std::string what, file_sync sync = file_sync::none) {
  atomic_file out(target, std::move(what));
  if (!text.empty()) std::fwrite(text.data(), 1, text.size(), out.get());
  out.commit(sync);
}

}  // namespace cpsdrive::base
