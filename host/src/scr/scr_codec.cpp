// The SCR message codec (host/include/cpsdrive/host/scr/scr_codec.hpp, docs/scr-protocol.md).
#include "cpsdrive/host/scr/scr_codec.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>

namespace cpsdrive::host::scr {

namespace {

// --- Encoding ---------------------------------------------------------------------------------

// Appends to a fixed buffer, always keeping one byte for the NUL; once something does not fit,
// every later write is dropped and ok() stays false.
class bounded_writer {
 public:
  bounded_writer(char* buf, std::size_t cap) noexcept : buf_(buf), cap_(cap) {}

  void text(std::string_view s) noexcept {
    if (!ok_ || s.size() > room()) {
      ok_ = false;
      return;
    }
    std::memcpy(buf_ + len_, s.data(), s.size());
    len_ += s.size();
  }
  // %.<precision>g of the value rounded to float, as `ostream << float` in scr_server.
  void real(double v, int precision) noexcept {
    char tmp[48];
    const auto r =
        std::to_chars(tmp, tmp + sizeof tmp, static_cast<float>(v), std::chars_format::general, precision);
    text(std::string_view(tmp, static_cast<std::size_t>(r.ptr - tmp)));
  }
  void integer(int v) noexcept {
    char tmp[16];
    const auto r = std::to_chars(tmp, tmp + sizeof tmp, v);
    text(std::string_view(tmp, static_cast<std::size_t>(r.ptr - tmp)));
  }
  bool ok() const noexcept { return ok_; }
  std::size_t length() const noexcept { return len_; }

 private:
  std::size_t room() const noexcept { return cap_ - 1 - len_; }
  char* buf_;
  std::size_t cap_;  // >= 1
  std::size_t len_ = 0;
  bool ok_ = true;
};

// One state message at the given precision; returns its length, or 0 if it does not fit.
std::size_t encode_at(const scr_sensors& s, char* buf, std::size_t cap, int precision) noexcept {
  bounded_writer w(buf, cap);
  const auto scalar = [&](std::string_view tag, double v) {
    w.text("(");
    w.text(tag);
    w.text(" ");
    w.real(v, precision);
    w.text(")");
  };
  const auto whole = [&](std::string_view tag, int v) {
    w.text("(");
    w.text(tag);
    w.text(" ");
    w.integer(v);
    w.text(")");
  };
  const auto list = [&](std::string_view tag, const auto& values) {
    w.text("(");
    w.text(tag);
    for (const double v : values) {
      w.text(" ");
      w.real(v, precision);
    }
    w.text(")");
  };
  // scr_server's drive(): this order, no separators between the groups.
  scalar("angle", s.angle_rad);
  scalar("curLapTime", s.cur_lap_time_s);
  scalar("damage", s.damage);
  scalar("distFromStart", s.dist_from_start_m);
  scalar("distRaced", s.dist_raced_m);
  scalar("fuel", s.fuel_l);
  whole("gear", s.gear);
  scalar("lastLapTime", s.last_lap_time_s);
  list("opponents", s.opponents_m);
  whole("racePos", s.race_pos);
  scalar("rpm", s.rpm);
  scalar("speedX", s.speed_x_kmh);
  scalar("speedY", s.speed_y_kmh);
  scalar("speedZ", s.speed_z_kmh);
  list("track", s.track_m);
  scalar("trackPos", s.track_pos);
  list("wheelSpinVel", s.wheel_spin_vel_radps);
  scalar("z", s.z_m);
  list("focus", s.focus_m);
  if (!w.ok()) return 0;
  buf[w.length()] = '\0';
  return w.length();
}

// --- Parsing ----------------------------------------------------------------------------------

// The datagram as scr_server sees it: `std::string(line)` of a NUL-padded buffer.
std::string_view as_c_string(std::string_view datagram) noexcept {
  const auto nul = datagram.find('\0');
  return nul == std::string_view::npos ? datagram : datagram.substr(0, nul);
}

bool is_space(char c) noexcept {
  return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r';
}

void skip_space(std::string_view& rest) noexcept {
  std::size_t i = 0;
  while (i < rest.size() && is_space(rest[i])) ++i;
  rest.remove_prefix(i);
}

// `istream >> string`: the next whitespace-delimited word.
std::string_view read_word(std::string_view& rest) noexcept {
  skip_space(rest);
  std::size_t i = 0;
  while (i < rest.size() && !is_space(rest[i])) ++i;
  const auto word = rest.substr(0, i);
  rest.remove_prefix(i);
  return word;
}

// `istream >> float`: a decimal number (optional sign, `.5`, `5.`, exponent); stops before the
// first character that cannot continue it. Non-finite and out-of-range numbers are unreadable.
std::optional<double> read_real(std::string_view& rest) noexcept {
  skip_space(rest);
  std::string_view s = rest;
  if (!s.empty() && s.front() == '+') {
    s.remove_prefix(1);
    if (!s.empty() && (s.front() == '+' || s.front() == '-')) return std::nullopt;
  }
  double v = 0.0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v, std::chars_format::general);
  if (r.ec != std::errc{} || !std::isfinite(v)) return std::nullopt;
  rest.remove_prefix(static_cast<std::size_t>(r.ptr - rest.data()));
  return v;
}

// `istream >> int`: optional sign and digits; `3.000` reads 3. Saturates instead of failing.
std::optional<int> read_int(std::string_view& rest) noexcept {
  skip_space(rest);
  std::size_t i = 0;
  bool negative = false;
  if (i < rest.size() && (rest[i] == '+' || rest[i] == '-')) negative = rest[i++] == '-';
  const std::size_t first_digit = i;
  long long magnitude = 0;
  constexpr long long limit = static_cast<long long>(std::numeric_limits<int>::max()) + 1;
  while (i < rest.size() && rest[i] >= '0' && rest[i] <= '9') {
    magnitude = std::min(limit, magnitude * 10 + (rest[i] - '0'));
    ++i;
  }
  if (i == first_digit) return std::nullopt;
  rest.remove_prefix(i);
  const long long v = negative ? -magnitude : std::min(magnitude, limit - 1);
  return static_cast<int>(v);
}

// Calls f(tag, rest_of_group) for each complete `(...)` group, the way SimpleParser::parse
// walks the text: from a '(' to the next ')', then on from the next '(' after it.
template <class F>
void for_each_group(std::string_view text, F&& f) {
  std::size_t open = text.find('(');
  while (open != std::string_view::npos) {
    const std::size_t close = text.find(')', open + 1);
    if (close == std::string_view::npos) return;  // an unterminated group ends the message
    std::string_view body = text.substr(open + 1, close - open - 1);
    const std::string_view tag = read_word(body);
    f(tag, body);
    open = text.find('(', close + 1);
  }
}

}  // namespace

std::size_t encode_sensors(const scr_sensors& s, char* buf, std::size_t cap) {
  if (buf == nullptr || cap == 0) return 0;
  for (int precision = 6; precision >= 3; --precision) {
    const std::size_t n = encode_at(s, buf, cap, precision);
    if (n > 0) return n;
  }
  buf[0] = '\0';
  return 0;
}

std::string encode_sensors(const scr_sensors& s) {
  char buf[max_message_bytes];
  const std::size_t n = encode_sensors(s, buf, sizeof buf);
  return std::string(buf, n);
}

scr_controls parse_controls(std::string_view datagram) noexcept {
  enum field { accel, brake, gear, steer, clutch, focus, meta, field_count };
  constexpr std::array<std::string_view, field_count> tags{"accel",  "brake", "gear", "steer",
                                                           "clutch", "focus", "meta"};
  std::array<bool, field_count> seen{};
  scr_controls c;
  for_each_group(as_c_string(datagram), [&](std::string_view tag, std::string_view body) {
    const auto it = std::find(tags.begin(), tags.end(), tag);
    if (it == tags.end()) return;  // unknown field
    const auto f = static_cast<std::size_t>(it - tags.begin());
    if (seen[f]) return;  // the first group with a tag decides, even if unreadable
    seen[f] = true;
    if (f == gear || f == focus || f == meta) {
      const auto v = read_int(body);
      if (!v) return;
      c.valid = true;
      if (f == gear) c.gear = std::clamp(*v, -1, 6);
      if (f == focus) c.focus_deg = (*v >= -90 && *v <= 90) ? *v : no_focus_request_deg;
      if (f == meta) c.meta = *v == 1 ? 1 : 0;
    } else {
      const auto v = read_real(body);
      if (!v) return;
      c.valid = true;
      if (f == accel) c.accel = std::clamp(*v, 0.0, 1.0);
      if (f == brake) c.brake = std::clamp(*v, 0.0, 1.0);
      if (f == steer) c.steer = std::clamp(*v, -1.0, 1.0);
      if (f == clutch) c.clutch = std::clamp(*v, 0.0, 1.0);
    }
  });
  return c;
}

scr_init parse_init(std::string_view datagram) noexcept {
  scr_init init;
  const std::string_view text = as_c_string(datagram);
  if (text.substr(0, 3) != "SCR") return init;
  init.accepted = true;
  bool done = false;
  for_each_group(text, [&](std::string_view tag, std::string_view body) {
    if (done || tag != "init") return;
    done = true;  // only the first init group counts
    std::array<double, track_sensor_count> angles{};
    for (double& a : angles) {
      const auto v = read_real(body);
      if (!v) return;  // fewer than 19 readable angles: keep the defaults
      a = *v;
    }
    init.angles_deg = angles;
    init.custom_angles = true;
  });
  return init;
}

}  // namespace cpsdrive::host::scr
