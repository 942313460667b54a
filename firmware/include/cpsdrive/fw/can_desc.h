// cpsdrive::fw description types of the CAN message set: what a signal and a message are, the codec's
// statuses and the bit-level helpers every generated encode/decode uses. The set itself (the tables,
// the structs, the per-message functions) is generated from firmware/can/cpsdrive.dbc into
// cpsdrive/fw/can_db.h at build time; this header is what that generated code is written against.
// Freestanding C-style C++ (C headers only). Everything here except signal_phys_to_raw and
// signal_raw_to_phys is integer-only, so the rv32 firmware needs no floating point to pack or check.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "cpsdrive/fw/can_frame.h"
#include "cpsdrive/fw/e2e.h"

namespace cpsdrive::fw {

enum class byte_order : uint8_t { intel = 0, motorola = 1 };  // DBC @1 / @0
enum class node : uint8_t { host = 0, ecu = 1 };

struct signal_desc {
  const char* name;
  uint32_t message_id;
  uint8_t start_bit;  // DBC start bit (Intel: LSB position; Motorola: MSB, sawtooth numbering)
  uint8_t length;     // bits, 1..32
  byte_order order;
  bool is_signed;
  double factor;  // physical = raw * factor + offset (host side only: data, never computed on rv32)
  double offset;
  double min;
  double max;
  const char* unit;
  int32_t none_raw;               // raw value meaning "not available" (a DBC VAL_ beyond max); -1 if none
  int64_t raw_min = 0;            // round((min - offset) / factor), exact (computed by the generator)
  int64_t raw_max = 0;            // round((max - offset) / factor)
  int8_t observation_index = -1;  // position in the accelerator's observation (DBC ObservationIndex)
};

struct message_desc {
  const char* name;
  uint32_t id;
  uint8_t dlc;
  uint16_t cycle_ms;  // DBC GenMsgCycleTime
  node sender;        // the receiver is the other node
  bool e2e;           // first two signals are crc and alive_counter
  uint16_t data_id;   // E2E DataID (0 when not protected)
  uint8_t first_signal;
  uint8_t signal_count;
};

enum class codec_status : uint8_t {
  ok = 0,
  null_pointer = 1,
  out_of_range = 2,       // encode: a value outside [min, max] (physical: after rounding)
  not_a_number = 3,       // encode: NaN
  wrong_id = 4,           // decode: the frame's id is not this message's
  wrong_dlc = 5,          // decode: the frame's length is not this message's
  raw_out_of_range = 6,   // decode: a raw value outside [raw_min, raw_max] (and not its none value)
  unknown_message = 7,    // generic calls: no such message
  wrong_value_count = 8,  // generic calls: value_count is not the message's signal count
};
const char* codec_status_name(codec_status status);

// Raw bit access of one signal in an 8-byte payload (two's complement for signed signals).
void pack_raw(const signal_desc& sig, uint64_t raw, uint8_t* data);
int64_t unpack_raw(const signal_desc& sig, const uint8_t* data);
// raw in [raw_min, raw_max], or the signal's none value.
constexpr bool signal_raw_valid(const signal_desc& sig, int64_t raw) {
  return (sig.none_raw >= 0 && raw == sig.none_raw) || (raw >= sig.raw_min && raw <= sig.raw_max);
}

// Physical <-> raw of one signal (the host's path). phys_to_raw rounds half away from zero and accepts
// a value whose rounded raw value is in [raw_min, raw_max] (so the float nearest a limit encodes), or
// with allow_none the none value; NaN is not_a_number, infinities and the rest out_of_range.
codec_status signal_phys_to_raw(const signal_desc& sig, double value, bool allow_none, int64_t* raw);
double signal_raw_to_phys(const signal_desc& sig, int64_t raw);

// Round half away from zero (no libm on the bare-metal target; constexpr for the table checks).
constexpr int64_t round_to_int64(double x) {
  return x >= 0.0 ? static_cast<int64_t>(x + 0.5) : -static_cast<int64_t>(-x + 0.5);
}
// The accepted raw interval of a signal.
constexpr int64_t signal_raw_min(const signal_desc& sig) {
  return sig.raw_min;
}
constexpr int64_t signal_raw_max(const signal_desc& sig) {
  return sig.raw_max;
}

// Specialised by the generated can_db.h for every raw and physical message struct: its index in
// message_table and its decode/encode (receive() of can_rx.h dispatches on it).
template <class Message>
struct message_traits;

}  // namespace cpsdrive::fw
