// cpsdrive::base the last step of every program that prints: standard output is flushed and checked.
// A full disk, /dev/full or a closed stdout makes writes fail silently (printf and std::cout only set an
// error flag), so without this a command would print nothing and still exit 0. One rule for all
// programs: such a run fails (exit 1, or its own non-zero code) with a message on stderr.
#pragma once

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>

namespace cpsdrive::base {

// Returns `exit_code`, or 1 when it was 0 and stdout could not be written (message on stderr).
inline int exit_code_after_stdout(int exit_code, const char* program) {
  std::cout.flush();
  errno = 0;
  const bool stream_failed = !std::cout.good();
  const bool file_failed = std::fflush(stdout) != 0 || std::ferror(stdout) != 0;
  if (!stream_failed && !file_failed) return exit_code;
  // errno still holds the reason when the failing write was the final flush; an earlier failed write
  // left only the stream's error flag.
  std::fprintf(stderr, "%s: cannot write standard output: %s\n", program,
               errno != 0 ? std::strerror(errno) : "a write failed (full disk, or output closed?)");
  return exit_code == 0 ? 1 : exit_code;
}

}  // namespace cpsdrive::base
