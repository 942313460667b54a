// cpsdrive::host::can logs in candump's -L format, one frame per line:
//   (1700000000.123456) vcan0 123#DEADBEEF        classic data frame, 11-bit id (3 hex digits)
//   (1700000000.123456) vcan0 1ABCDEF0#00         extended id (8 hex digits)
//   (1700000000.123456) vcan0 123#R               remote frame (123#R4: with DLC 4)
//   (1700000000.123456) vcan0 123##1112233        CAN FD: '##', one hex digit of flags (1 = BRS,
//                                                 2 = ESI), then the data
//   (1700000000.123456) vcan0 20000004#0004000000000000   error frame: CAN_ERR_FLAG | class bits
// This is the format canplayer replays and candump -L writes (can-utils' lib.c), so logs go both ways
// between the project and can-utils. Parsing never throws on bad input: it returns an error naming
// the line and the problem.
#pragma once

#include <chrono>
#include <cstddef>
#include <istream>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "cpsdrive/host/can/can_frame.hpp"

namespace cpsdrive::host::can {

inline constexpr std::uint32_t can_err_flag = 0x2000'0000U;  // linux/can.h CAN_ERR_FLAG

struct log_entry {
  std::chrono::nanoseconds time{};  // since the epoch (microsecond resolution in the file)
  std::string interface;
  frame f{};
};

// One line, without the newline: "(sec.usec) iface frame".
std::string format_log_line(const log_entry& e);
// "123#DEADBEEF", "123##1AABB", "123#R": the frame part alone (cansend's syntax).
std::string format_frame(const frame& f);

struct log_error {
  std::size_t line = 0;  // 1-based
  std::string message;
};

// Parses one line (no newline); the error's line is 0 (the caller knows it).
std::variant<log_entry, log_error> parse_log_line(std::string_view line);
// Parses cansend's frame syntax ("123#DEADBEEF", "123##1AABB", "123#R", "1ABCDEF0#00").
std::variant<frame, log_error> parse_frame(std::string_view text);

// A whole log: blank lines and lines starting with '#' are skipped; the first bad line stops the
// read with an error naming it.
struct parsed_log {
  std::vector<log_entry> entries;
  std::optional<log_error> error;
};
parsed_log read_log(std::istream& in);

// Writes entries as lines, flushing after each so a crash loses at most the line being written.
class log_writer {
 public:
  explicit log_writer(std::ostream& out) : out_(out) {}
  void write(const log_entry& e);
  std::size_t written() const { return written_; }

 private:
  std::ostream& out_;
  std::size_t written_ = 0;
};

}  // namespace cpsdrive::host::can
