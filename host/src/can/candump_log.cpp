// cpsdrive::host::can candump -L logs (host/include/cpsdrive/host/can/candump_log.hpp). The syntax follows
// can-utils' lib.c (sprint_canframe / parse_canframe) as documented in candump(1) and cansend(1).
#include "cpsdrive/host/can/candump_log.hpp"

#include <charconv>
#include <cstdio>

namespace cpsdrive::host::can {

namespace {

constexpr char hex_digits[] = "0123456789ABCDEF";

int hex_value(char c) noexcept {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

// Text from the input as an error shows it: in quotes, and cut after 48 characters, so a garbage
// megabyte line does not come back whole on stderr.
std::string quoted(std::string_view text) {
  constexpr std::size_t shown = 48;
  std::string q(1, '\'');  // appended piece by piece: g++ 12 warns falsely (-Wrestrict) on "'" + s + "'"
  q.append(text.substr(0, shown));
  if (text.size() <= shown) return q.append(1, '\'');
  return q.append("...' (").append(std::to_string(text.size())).append(" characters)");
}

log_error bad(std::string message) {
  return log_error{0, std::move(message)};
}

}  // namespace

std::string format_frame(const frame& f) {
  std::string s;
  char id[16];
  if (f.error) {
    std::snprintf(id, sizeof id, "%08X", static_cast<unsigned>((f.id & max_extended_id) | can_err_flag));
  } else if (f.extended) {
    std::snprintf(id, sizeof id, "%08X", static_cast<unsigned>(f.id & max_extended_id));
  } else {
    std::snprintf(id, sizeof id, "%03X", static_cast<unsigned>(f.id & max_standard_id));
  }
  s += id;
  s += '#';
  if (f.remote) {
    s += 'R';
    if (f.len > 0 && f.len <= max_classic_len) s += hex_digits[f.len];
    return s;
  }
  if (f.fd) {
    s += '#';
    s += hex_digits[(f.brs ? 1 : 0) | (f.esi ? 2 : 0)];
  }
  for (std::size_t i = 0; i < f.len && i < max_fd_len; ++i) {
    s += hex_digits[f.data[i] >> 4];
    s += hex_digits[f.data[i] & 0xF];
  }
  return s;
}

std::string format_log_line(const log_entry& e) {
  const auto us = std::chrono::duration_cast<std::chrono::microseconds>(e.time).count();
  char stamp[48];
  std::snprintf(stamp, sizeof stamp, "(%010lld.%06lld) ", static_cast<long long>(us / 1'000'000),
                static_cast<long long>(us % 1'000'000));
  return stamp + e.interface + " " + format_frame(e.f);
}

std::variant<frame, log_error> parse_frame(std::string_view t) {
  const std::size_t hash = t.find('#');
  if (hash == std::string_view::npos) return bad("no '#' between id and data in " + quoted(t));
  const std::string_view id_text = t.substr(0, hash);
  if (id_text.size() != 3 && id_text.size() != 8) {
    return bad("id " + quoted(id_text) + " must have 3 (standard) or 8 (extended) hex digits");
  }
  std::uint32_t id = 0;
  for (char c : id_text) {
    const int v = hex_value(c);
    if (v < 0) return bad("id " + quoted(id_text) + " is not hexadecimal");
    id = id * 16 + static_cast<std::uint32_t>(v);
  }
  frame f{};
  if (id_text.size() == 3) {
    if (id > max_standard_id) return bad("standard id 0x" + std::string(id_text) + " exceeds 0x7FF");
    f.id = id;
  } else if ((id & can_err_flag) != 0) {
    f.error = true;
    f.extended = true;
    f.id = id & max_extended_id;
  } else {
    if (id > max_extended_id) return bad("extended id 0x" + std::string(id_text) + " exceeds 0x1FFFFFFF");
    f.extended = true;
    f.id = id;
  }
  std::string_view rest = t.substr(hash + 1);
  if (!rest.empty() && (rest[0] == 'R' || rest[0] == 'r')) {
    if (f.error) return bad("an error frame cannot be a remote frame");
    f.remote = true;
    if (rest.size() == 2) {
      const int dlc = hex_value(rest[1]);
      if (dlc < 0 || dlc > 8) return bad("remote frame DLC " + quoted(rest.substr(1)) + " is not 0..8");
      f.len = static_cast<std::uint8_t>(dlc);
    } else if (rest.size() > 2) {
      return bad("unexpected text after the remote frame's DLC: " + quoted(rest));
    }
    return f;
  }
  std::size_t max_len = max_classic_len;
  if (!rest.empty() && rest[0] == '#') {
    if (f.error) return bad("an error frame cannot be a CAN FD frame");
    if (rest.size() < 2) return bad("CAN FD frame without its flags digit after '##'");
    const int flags = hex_value(rest[1]);
    if (flags < 0) return bad("CAN FD flags " + quoted(rest.substr(1, 1)) + " are not a hex digit");
    f.fd = true;
    f.brs = (flags & 1) != 0;
    f.esi = (flags & 2) != 0;
    max_len = max_fd_len;
    rest = rest.substr(2);
  }
  std::size_t len = 0;
  for (std::size_t i = 0; i < rest.size();) {
    if (rest[i] == '.') {  // cansend allows '.' between bytes for readability
      ++i;
      continue;
    }
    if (i + 1 >= rest.size()) return bad("odd number of hex digits in the data " + quoted(rest));
    const int hi = hex_value(rest[i]);
    const int lo = hex_value(rest[i + 1]);
    if (hi < 0 || lo < 0) return bad("data " + quoted(rest) + " is not hexadecimal");
    if (len >= max_len) {
      return bad("more than " + std::to_string(max_len) + " data bytes in " + quoted(rest));
    }
    f.data[len++] = static_cast<std::uint8_t>(hi * 16 + lo);
    i += 2;
  }
  if (f.fd && !is_valid_fd_len(len)) {
    return bad("CAN FD length " + std::to_string(len) + " is not one of 0..8, 12, 16, 20, 24, 32, 48, 64");
  }
  f.len = static_cast<std::uint8_t>(len);
  return f;
}

std::variant<log_entry, log_error> parse_log_line(std::string_view line) {
  if (line.size() < 3 || line[0] != '(') return bad("expected '(seconds.microseconds)' at the start");
  const std::size_t close = line.find(')');
  if (close == std::string_view::npos) return bad("no ')' after the timestamp");
  const std::string_view stamp = line.substr(1, close - 1);
  const std::size_t dot = stamp.find('.');
  if (dot == std::string_view::npos || stamp.size() - dot - 1 != 6) {
    return bad("timestamp " + quoted(stamp) + " is not seconds.microseconds (6 digits)");
  }
  long long sec = 0;
  long long usec = 0;
  const auto r1 = std::from_chars(stamp.data(), stamp.data() + dot, sec);
  const auto r2 = std::from_chars(stamp.data() + dot + 1, stamp.data() + stamp.size(), usec);
  if (r1.ec != std::errc{} || r1.ptr != stamp.data() + dot || r2.ec != std::errc{} ||
      r2.ptr != stamp.data() + stamp.size() || sec < 0 || usec < 0) {
    return bad("timestamp " + quoted(stamp) + " is not a number");
  }
  // The time is kept in int64 nanoseconds (until the year 2262): a larger second count would overflow.
  if (sec > std::chrono::duration_cast<std::chrono::seconds>(std::chrono::nanoseconds::max()).count() - 1) {
    return bad("timestamp " + quoted(stamp) + " is out of range");
  }
  std::string_view rest = line.substr(close + 1);
  if (rest.empty() || rest[0] != ' ') return bad("expected a space after the timestamp");
  rest.remove_prefix(1);
  const std::size_t space = rest.find(' ');
  if (space == std::string_view::npos || space == 0)
    return bad("expected '<interface> <frame>' after the timestamp");
  log_entry e{};
  e.time = std::chrono::seconds(sec) + std::chrono::microseconds(usec);
  e.interface = std::string(rest.substr(0, space));
  std::string_view frame_text = rest.substr(space + 1);
  // candump -L may append " T" / " R" (sent / received) with -x; ignore such a suffix.
  if (const std::size_t extra = frame_text.find(' '); extra != std::string_view::npos) {
    frame_text = frame_text.substr(0, extra);
  }
  auto parsed = parse_frame(frame_text);
  if (auto* err = std::get_if<log_error>(&parsed)) return *err;
  e.f = std::get<frame>(parsed);
  e.f.timestamp = e.time;
  return e;
}

parsed_log read_log(std::istream& in) {
  parsed_log out;
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    auto parsed = parse_log_line(line);
    if (auto* err = std::get_if<log_error>(&parsed)) {
      out.error = log_error{number, err->message};
      return out;
    }
    out.entries.push_back(std::move(std::get<log_entry>(parsed)));
  }
  return out;
}

void log_writer::write(const log_entry& e) {
  out_ << format_log_line(e) << '\n';
  out_.flush();
  ++written_;
}

}  // namespace cpsdrive::host::can
