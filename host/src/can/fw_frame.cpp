// cpsdrive::host::can host <-> message-set frames (host/include/cpsdrive/host/can/fw_frame.hpp).
#include "cpsdrive/host/can/fw_frame.hpp"

#include <algorithm>

namespace cpsdrive::host::can {

std::variant<fw::can_frame, std::string> to_fw_frame(const frame& f) {
  if (f.error) return std::string("an error frame");
  if (f.remote) return std::string("a remote frame");
  if (f.fd) return std::string("a CAN FD frame");
  if (f.extended) return std::string("an extended-id frame");
  if (f.len > 8) return std::string("longer than 8 bytes");
  fw::can_frame out{};
  out.id = f.id;
  out.dlc = f.len;
  std::copy_n(f.data.begin(), f.len, out.data);
  return out;
}

frame from_fw_frame(const fw::can_frame& f) {
  frame out{};
  out.id = f.id;
  out.len = static_cast<std::uint8_t>(std::min<unsigned>(f.dlc, 8));
  std::copy_n(f.data, out.len, out.data.begin());
  return out;
}

}  // namespace cpsdrive::host::can
