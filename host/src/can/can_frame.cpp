// cpsdrive::host::can frames (host/include/cpsdrive/host/can/can_frame.hpp).
#include "cpsdrive/host/can/can_frame.hpp"

#include <algorithm>
#include <cstdio>

namespace cpsdrive::host::can {

bool is_valid_fd_len(std::size_t len) noexcept {
  if (len <= 8) return true;
  switch (len) {
    case 12:
    case 16:
    case 20:
    case 24:
    case 32:
    case 48:
    case 64:
      return true;
    default:
      return false;
  }
}

std::uint8_t dlc_of_len(std::size_t len) noexcept {
  if (len <= 8) return static_cast<std::uint8_t>(len);
  constexpr std::size_t fd_lens[] = {12, 16, 20, 24, 32, 48, 64};
  for (std::uint8_t i = 0; i < 7; ++i) {
    if (len <= fd_lens[i]) return static_cast<std::uint8_t>(9 + i);
  }
  return 15;
}

std::optional<std::string> frame_problem(const frame& f) {
  if (f.error) return "error frames are reported by a controller, they cannot be sent";
  const std::uint32_t max_id = f.extended ? max_extended_id : max_standard_id;
  if (f.id > max_id) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "id 0x%X does not fit %d bits", static_cast<unsigned>(f.id),
                  f.extended ? 29 : 11);
    return std::string(buf);
  }
  if (f.fd) {
    if (f.remote) return "CAN FD has no remote frames";
    if (!is_valid_fd_len(f.len))
      return "CAN FD length " + std::to_string(f.len) + " is not one of 0..8, 12, 16, 20, 24, 32, 48, 64";
  } else {
    if (f.brs || f.esi) return "BRS/ESI flags on a classic frame";
    if (f.len > max_classic_len) return "classic CAN length " + std::to_string(f.len) + " > 8";
  }
  return std::nullopt;
}

bool operator==(const frame& a, const frame& b) noexcept {
  return a.id == b.id && a.extended == b.extended && a.fd == b.fd && a.brs == b.brs && a.esi == b.esi &&
         a.remote == b.remote && a.error == b.error && a.len == b.len &&
         std::equal(a.data.begin(), a.data.begin() + std::min<std::size_t>(a.len, max_fd_len),
                    b.data.begin());
}

frame make_frame(std::uint32_t id, std::initializer_list<std::uint8_t> bytes, bool extended) {
  frame f{};
  f.id = id;
  f.extended = extended;
  f.len = static_cast<std::uint8_t>(std::min(bytes.size(), max_fd_len));
  std::copy_n(bytes.begin(), f.len, f.data.begin());
  return f;
}

}  // namespace cpsdrive::host::can
