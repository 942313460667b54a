// cpsdrive::host::monitor a recording that is never half a file under its final name: written as it
// comes into "<path>.part" beside the target, flushed after each write_line, and renamed onto the
// target by commit(). Unlike base::atomic_file (which removes its temp file when the run is abandoned),
// the .part file is kept when the process dies before commit (a crash, SIGKILL): it holds every line
// written so far, nothing recorded is lost, and the target is untouched. The monitor catches SIGINT and
// SIGTERM and commits, so those end in a complete file.
//
// Target rules as atomic_file's (docs/cli.md, "Output files"): a regular file or nothing yet gets the
// .part protocol (an existing file keeps its permission bits); a symlink is followed; a character
// device or FIFO (/dev/null, /dev/stdout) is written directly; a directory or block device is refused.
// A .part file already there (from an interrupted run) is refused by name rather than overwritten.
// Errors throw std::runtime_error "<what> '<path>': <reason>".
#pragma once

#include <sys/types.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>

namespace cpsdrive::host::monitor {

class part_file {
 public:
  part_file(std::filesystem::path target, std::string what);
  ~part_file();
  part_file(const part_file&) = delete;
  part_file& operator=(const part_file&) = delete;

  // The line and a newline, then a flush to the kernel; throws on a write error.
  void write_line(std::string_view line);
  // Flushes, closes and renames the .part file onto the target (a device: closes it).
  void commit();

  const std::filesystem::path& target() const { return target_; }
  // What is being written: "<target>.part", or the target itself for a device or FIFO.
  const std::filesystem::path& written_path() const { return written_; }
  bool committed() const { return committed_; }

 private:
  [[noreturn]] void fail(const std::string& reason) const;

  std::filesystem::path target_;
  std::filesystem::path dest_;     // the regular file the rename replaces (a symlink's end)
  std::filesystem::path written_;  // the .part file, or the device
  std::string what_;
  std::FILE* file_ = nullptr;
  bool direct_ = false;
  bool keep_mode_ = false;
  mode_t mode_ = 0;
  bool committed_ = false;
};

}  // namespace cpsdrive::host::monitor
