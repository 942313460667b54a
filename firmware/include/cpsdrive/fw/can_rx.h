// cpsdrive::fw the checked receive of the message set: one call per frame that checks, in the order a
// receiver must, is the id the expected one, is the length right, does the E2E protection hold (CRC,
// alive counter: per message, with its own e2e_receiver), do the raw values decode into range, and
// yields the typed message or the verdict. Only an "accepted" frame's values may be used. The ECU
// runs it on the SENSOR frames, the host on ACTUATION; tools (cpsdrive can-monitor) on everything
// through the generic message_rx_check. Freestanding: C headers only, no heap.
//
//   message_rx rx;  message_rx_init(&rx, 1);
//   sensor_ego_raw ego;                       // or sensor_ego: the physical struct
//   if (receive(&rx, frame, &ego).verdict == rx_verdict::accepted) use(ego);
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "cpsdrive/fw/can_frame.h"
#include "cpsdrive/fw/can_messages.h"
#include "cpsdrive/fw/e2e.h"

namespace cpsdrive::fw {

enum class rx_verdict : uint8_t {
  accepted = 0,      // values usable (E2E initial, ok or ok_some_lost for protected messages)
  unknown_id = 1,    // not in the message set: ignored
  wrong_dlc = 2,     // the id is ours but the length is not
  e2e_rejected = 3,  // CRC, repeated or out-of-sequence counter: see e2e
  bad_value = 4,     // a raw value outside its signal's range: see codec
  wrong_id = 5,      // receive<M>(): a frame of another message of the set (its E2E state untouched)
};
const char* rx_verdict_name(rx_verdict verdict);

struct rx_result {
  rx_verdict verdict;
  const message_desc* message;  // the frame's message; nullptr for unknown_id
  e2e_status e2e;               // protected messages: the receiver's status; else ok
  codec_status codec;           // the decode's status (ok when accepted)
};

// One E2E receiver per protected message of the set.
struct message_rx {
  e2e_receiver receivers[message_count];
};
// max_delta: the largest alive-counter jump accepted as ok_some_lost (1..14).
void message_rx_init(message_rx* rx, uint8_t max_delta);

// The checks before decoding, for the message at message_table[message_index]: id (unknown_id or
// wrong_id), length, and the E2E receiver of that message. accepted means "decode it now".
rx_result message_rx_check_frame(message_rx* rx, const can_frame& frame, size_t message_index);

// The checked receive of one message: Message is a generated raw or physical struct (sensor_ego_raw,
// actuation, ...). *out is written only when the verdict is accepted.
template <class Message>
rx_result receive(message_rx* rx, const can_frame& frame, Message* out) {
  rx_result r = message_rx_check_frame(rx, frame, message_traits<Message>::index);
  if (r.verdict != rx_verdict::accepted) return r;
  r.codec = out != nullptr ? message_traits<Message>::decode(frame, out) : codec_status::null_pointer;
  if (r.codec != codec_status::ok) r.verdict = rx_verdict::bad_value;
  return r;
}

// The same for any message of the set (monitors): writes the physical values (table order; at least
// the message's signal count) to values when accepted; values may be nullptr to check only.
rx_result message_rx_check(message_rx* rx, const can_frame& frame, double* values, size_t value_count);

}  // namespace cpsdrive::fw
