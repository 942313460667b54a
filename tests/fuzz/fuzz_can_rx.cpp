// Fuzz target: CAN frames into the firmware's checked receive (fw::message_rx_check: id, length,
// E2E CRC and alive counter, raw value ranges, decode), with the E2E receivers' state carried
// from frame to frame within one input. Input: byte 0 picks max_delta (1..14); then records of 11
// bytes, one frame each: id (2 bytes, little-endian, masked to 11 bits), dlc (0..15, clamped to 8
// like a controller), 8 data bytes. Properties: no crash or UB; an accepted protected frame had a
// usable E2E status and its values re-encode into a frame that decodes to the same values (but the CRC).
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "cpsdrive/fw/can_db.h"
#include "cpsdrive/fw/can_messages.h"
#include "cpsdrive/fw/can_rx.h"
#include "fuzz_check.hpp"

namespace fw = cpsdrive::fw;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  fw::message_rx rx;
  fw::message_rx_init(&rx, static_cast<std::uint8_t>(data[0] % 14u + 1u));
  constexpr std::size_t record = 11;
  for (std::size_t at = 1; at + record <= size; at += record) {
    const std::uint8_t* r = data + at;
    fw::can_frame frame{};
    frame.id = (static_cast<std::uint32_t>(r[0]) | static_cast<std::uint32_t>(r[1]) << 8) & fw::can_max_std_id;
    const std::uint8_t dlc = static_cast<std::uint8_t>(r[2] & 0x0Fu);
    frame.dlc = dlc > fw::can_max_dlc ? fw::can_max_dlc : dlc;
    std::memcpy(frame.data, r + 3, sizeof frame.data);

    double values[fw::max_signals_per_message] = {};
    const fw::rx_result res = fw::message_rx_check(&rx, frame, values, fw::max_signals_per_message);
    if (res.verdict == fw::rx_verdict::unknown_id) {
      FUZZ_CHECK(res.message == nullptr);
      continue;
    }
    FUZZ_CHECK(res.message != nullptr && res.message->id == frame.id);
    if (res.verdict != fw::rx_verdict::accepted) continue;
    FUZZ_CHECK(frame.dlc == res.message->dlc);
    if (res.message->e2e) FUZZ_CHECK(fw::e2e_status_usable(res.e2e));

    fw::can_frame again{};
    FUZZ_CHECK(fw::encode_message(frame.id, values, res.message->signal_count, &again) == fw::codec_status::ok);
    double values2[fw::max_signals_per_message] = {};
    FUZZ_CHECK(fw::decode_message(again, values2, res.message->signal_count) == fw::codec_status::ok);
    // The CRC (signal 0 of a protected message) is recomputed and differs when the received frame
    // had bits set that no signal covers: every other value survives.
    for (std::size_t i = res.message->e2e ? 1 : 0; i < res.message->signal_count; ++i) {
      FUZZ_CHECK(values2[i] == values[i]);
    }
  }
  return 0;
}
