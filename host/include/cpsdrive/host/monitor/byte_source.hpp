// cpsdrive::host::monitor where the UART bytes come from: a terminal (the ECU emulator's
// pseudo-terminal, a USB serial adapter), a recorded log file (to its end, or like `tail -f` with
// follow), or a pipe. POSIX; knows nothing of telemetry.
//
// - A terminal is put in raw mode (cfmakeraw: no echo, no line editing, no signals from ^C, no
//   flow control, no byte translation; 8 data bits, receiver on, modem lines ignored) at 115200 baud
//   (the ECU's rate; a pty ignores it) and restored when the source closes. It ends when the other
//   side closes it: read() returning 0 or EIO (a pty whose master closed) is a normal end.
// - A regular file is read to its end; with follow, the source then waits for it to grow (and
//   starts again from byte 0 if it was truncated) until the caller stops asking.
// - A FIFO is opened blocking (it waits for a writer) and ends when the writers close it; follow does
//   not apply to it or to terminals.
// Errors throw std::runtime_error "input '<path>': <reason>" (the errno text).
#pragma once

#include <termios.h>

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace cpsdrive::host::monitor {

enum class source_kind { regular_file, terminal, stream };

enum class read_status {
  data,  // n bytes were read
  idle,  // nothing within the wait (a terminal, a pipe, or a followed file that did not grow)
  end,   // end of the input: end of file (not followed), a closed terminal, writers gone
};

struct read_result {
  read_status status = read_status::idle;
  std::size_t n = 0;
};

class byte_source {
 public:
  byte_source(std::string path, bool follow);
  ~byte_source();
  byte_source(const byte_source&) = delete;
  byte_source& operator=(const byte_source&) = delete;

  const std::string& path() const { return path_; }
  source_kind kind() const { return kind_; }
  // "terminal", "file", "file (followed)", "stream".
  std::string describe() const;

  // Reads what is there, waiting at most `wait` for it; a signal during the wait returns idle so the
  // caller can look at its stop flag. Throws on a read error (EIO of a terminal is an end, not one).
  read_result read(std::span<std::uint8_t> buffer, std::chrono::milliseconds wait);

 private:
  std::string path_;
  bool follow_;
  int fd_ = -1;
  source_kind kind_ = source_kind::stream;
  bool restore_termios_ = false;
  termios saved_{};
  std::uint64_t offset_ = 0;  // regular files: bytes read so far (truncation check)
};

}  // namespace cpsdrive::host::monitor
