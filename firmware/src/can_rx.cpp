// cpsdrive::fw checked receive of the message set (firmware/include/cpsdrive/fw/can_rx.h): the checks
// before decoding. Integer-only, like the raw codec (the generic, physical message_rx_check is in
// can_phys.cpp).
#include "cpsdrive/fw/can_rx.h"

namespace cpsdrive::fw {

const char* rx_verdict_name(rx_verdict verdict) {
  switch (verdict) {
    case rx_verdict::accepted:
      return "accepted";
    case rx_verdict::unknown_id:
      return "unknown_id";
    case rx_verdict::wrong_dlc:
      return "wrong_dlc";
    case rx_verdict::e2e_rejected:
      return "e2e_rejected";
    case rx_verdict::bad_value:
      return "bad_value";
    case rx_verdict::wrong_id:
      return "wrong_id";
  }
  return "?";
}

void message_rx_init(message_rx* rx, uint8_t max_delta) {
  if (rx == nullptr) return;
  for (size_t i = 0; i < message_count; ++i) {
    e2e_receiver_init(&rx->receivers[i], message_table[i].data_id, max_delta);
  }
}

rx_result message_rx_check_frame(message_rx* rx, const can_frame& frame, size_t message_index) {
  rx_result r{rx_verdict::unknown_id, nullptr, e2e_status::ok, codec_status::ok};
  const message_desc* m = find_message(frame.id);
  if (m == nullptr || rx == nullptr || message_index >= message_count) return r;
  r.message = m;
  if (m != &message_table[message_index]) {
    // Another message of the set: its receiver must not see it, or its counter would move.
    r.verdict = rx_verdict::wrong_id;
    r.codec = codec_status::wrong_id;
    return r;
  }
  if (frame.dlc != m->dlc) {
    r.verdict = rx_verdict::wrong_dlc;
    r.codec = codec_status::wrong_dlc;
    return r;
  }
  if (m->e2e) {
    r.e2e = e2e_receiver_check(&rx->receivers[message_index], frame);
    if (!e2e_status_usable(r.e2e)) {
      r.verdict = rx_verdict::e2e_rejected;
      return r;
    }
  }
  r.verdict = rx_verdict::accepted;
  return r;
}

}  // namespace cpsdrive::fw
