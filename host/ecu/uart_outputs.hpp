// cpsdrive-ecu: where the board's UART goes. The monitoring machine attaches to a pseudo-terminal
// (picocom, screen, `cpsdrive monitor --input /dev/pts/N`), and a log file keeps the raw byte stream
// (what `cpsdrive monitor --input FILE` reads afterwards). Both get every byte as the board sends it:
// the log is written with write(2) per chunk (nothing buffered in the process, so a killed ECU loses
// nothing it had sent), the pty's line discipline is raw (the telemetry is binary: no CR/LF mapping, no
// echo). When no one reads the pty and its buffer is full, bytes for it are dropped and counted, never
// waited for: the board's UART does not stop for a missing listener.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace cpsdrive::ecu_app {

class uart_outputs {
 public:
  uart_outputs() = default;
  ~uart_outputs();
  uart_outputs(const uart_outputs&) = delete;
  uart_outputs& operator=(const uart_outputs&) = delete;

  // Throws std::runtime_error naming the file and the reason.
  void open_log(const std::string& path);
  // Creates the pty; returns the path of its terminal side (/dev/pts/N). link: also a symlink there.
  std::string open_pty(const std::string& link = {});
  void write(const std::vector<std::uint8_t>& bytes);

  std::uint64_t bytes() const noexcept { return bytes_; }
  std::uint64_t pty_dropped() const noexcept { return pty_dropped_; }

 private:
  int log_fd_ = -1;
  int pty_master_ = -1;
  int pty_slave_ = -1;  // kept open: the terminal stays configured and readable between readers
  std::string link_;
  std::uint64_t bytes_ = 0;
  std::uint64_t pty_dropped_ = 0;
};

}  // namespace cpsdrive::ecu_app
