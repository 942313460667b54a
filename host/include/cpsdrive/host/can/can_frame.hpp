// cpsdrive::host::can frames as the host's buses carry them: classic CAN (0..8 bytes) and CAN FD
// (0..64 bytes in the FD lengths), standard (11-bit) or extended (29-bit) ids, remote and error frames,
// with the time the frame was received (kernel timestamp on SocketCAN, bus time on the in-process bus).
// Part of host/. The ECU's own 8-byte frame (firmware/include/cpsdrive/fw/can_frame.h) converts to this.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>

namespace cpsdrive::host::can {

inline constexpr std::uint32_t max_standard_id = 0x7FF;
inline constexpr std::uint32_t max_extended_id = 0x1FFF'FFFF;
inline constexpr std::size_t max_classic_len = 8;
inline constexpr std::size_t max_fd_len = 64;

struct frame {
  std::uint32_t id = 0;   // 11 bits, or 29 when extended; for error frames the CAN_ERR_* class bits
  bool extended = false;  // 29-bit identifier
  bool fd = false;        // CAN FD frame
  bool brs = false;       // FD: bit-rate switch
  bool esi = false;       // FD: error state indicator of the sender
  bool remote = false;    // classic remote transmission request (no data)
  bool error = false;     // an error frame reported by the controller (not sent on the wire)
  std::uint8_t len = 0;   // data bytes (remote frames: the requested DLC)
  std::array<std::uint8_t, max_fd_len> data{};
  std::chrono::nanoseconds timestamp{};  // receive time (0 for frames not yet sent)

  std::string_view bytes() const { return {reinterpret_cast<const char*>(data.data()), len}; }
};

// Frame data lengths CAN FD can carry: 0..8, 12, 16, 20, 24, 32, 48, 64.
bool is_valid_fd_len(std::size_t len) noexcept;
// The DLC code (0..15) of a length; len must be valid for the frame type.
std::uint8_t dlc_of_len(std::size_t len) noexcept;

// Why a frame cannot be sent, or std::nullopt when it is well formed: id range, length for its type,
// remote FD frames, error frames (received only).
std::optional<std::string> frame_problem(const frame& f);

bool operator==(const frame& a, const frame& b) noexcept;  // compares everything but the timestamp

// A classic data frame with these bytes (at most 8; more are an error for frame_problem to name).
frame make_frame(std::uint32_t id, std::initializer_list<std::uint8_t> bytes, bool extended = false);

}  // namespace cpsdrive::host::can
