// cpsdrive::host::monitor recordings written as "<path>.part" and renamed at the end (part_file.hpp).
#include "cpsdrive/host/monitor/part_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>
#include <utility>

namespace cpsdrive::host::monitor {

part_file::part_file(std::filesystem::path target, std::string what)
    : target_(std::move(target)), what_(std::move(what)) {
  namespace fs = std::filesystem;
  // What the target is, through any symlinks (stat follows them, /proc/self/fd links to pipes too).
  struct stat st {};
  const bool exists = ::stat(target_.c_str(), &st) == 0;
  if (exists && S_ISDIR(st.st_mode)) fail("is a directory");
  if (exists && S_ISBLK(st.st_mode)) fail("is a block device (refused: not an output file)");
  if (exists && !S_ISREG(st.st_mode)) {  // a character device, FIFO or socket (/dev/stdout): in place
    file_ = std::fopen(target_.c_str(), "ab");
    if (file_ == nullptr) fail(std::string("cannot open: ") + std::strerror(errno));
    direct_ = true;
    written_ = target_;
    return;
  }
  // A regular file or nothing yet: the file a symlink at the target leads to (one link at a time, at
  // most 40, as the kernel), so the .part file sits beside it and the rename replaces it, not the link.
  fs::path dest = target_;
  std::error_code ec;
  for (int depth = 0; fs::is_symlink(fs::symlink_status(dest, ec)); ++depth) {
    if (depth == 40) fail("too many levels of symbolic links");
    const fs::path next = fs::read_symlink(dest, ec);
    if (ec) fail("cannot follow the symlink: " + ec.message());
    dest = next.is_absolute() ? next : dest.parent_path() / next;
  }
  if (exists) {
    keep_mode_ = true;
    mode_ = st.st_mode & 07777;
  }
  dest_ = dest;
  written_ = dest.string() + ".part";
  // O_EXCL: an earlier run's .part (its recording) is never overwritten, nor a planted link followed.
  const int fd = ::open(written_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) {
    const int err = errno;
    if (err == EEXIST) {
      // (appended, not "'" + string: g++ 12 reports a false -Wrestrict for that at -O3)
      std::string why = "'";
      why += written_.string();
      why += "' exists (the recording of an interrupted run?): move it away first";
      fail(why);
    }
    fail("cannot create '" + written_.string() + "': " + std::strerror(err));
  }
  file_ = ::fdopen(fd, "wb");
  if (file_ == nullptr) {
    const int err = errno;
    ::close(fd);
    fail(std::string("cannot open: ") + std::strerror(err));
  }
}

part_file::~part_file() {
  // Not committed (an exception on the way out): the .part file stays with what it holds.
  if (file_ != nullptr) std::fclose(file_);
}

void part_file::write_line(std::string_view line) {
  if (file_ == nullptr) fail("write after commit");
  const bool ok = std::fwrite(line.data(), 1, line.size(), file_) == line.size() &&
                  std::fputc('\n', file_) != EOF && std::fflush(file_) == 0;
  if (!ok) fail(std::string("cannot write '") + written_.string() + "': " + std::strerror(errno));
}

void part_file::commit() {
  if (file_ == nullptr) return;
  if (std::fflush(file_) != 0 || std::ferror(file_) != 0) {
    fail(std::string("cannot write '") + written_.string() + "': " + std::strerror(errno));
  }
  if (!direct_ && keep_mode_ && ::fchmod(::fileno(file_), mode_) != 0) {
    fail(std::string("cannot set the mode of '") + written_.string() + "': " + std::strerror(errno));
  }
  const int closed = std::fclose(file_);
  file_ = nullptr;
  if (closed != 0) fail(std::string("cannot write '") + written_.string() + "': " + std::strerror(errno));
  if (!direct_ && std::rename(written_.c_str(), dest_.c_str()) != 0) {
    fail("cannot rename '" + written_.string() + "' onto it: " + std::strerror(errno));
  }
  committed_ = true;
}

void part_file::fail(const std::string& reason) const {
  throw std::runtime_error(what_ + " '" + target_.string() + "': " + reason);
}

}  // namespace cpsdrive::host::monitor
