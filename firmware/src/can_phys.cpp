// cpsdrive::fw physical (floating-point) part of the message set's codec: scaling of one signal, the
// generic table-driven encode/decode for tools, and the generic checked receive. The host's path; the
// firmware's raw path (can_pack.cpp, can_rx.cpp, the generated can_db_raw.cpp) never calls into here.
#include "cpsdrive/fw/can_messages.h"
#include "cpsdrive/fw/can_rx.h"

namespace cpsdrive::fw {
namespace {

// ECU_STATUS.sensor_e2e_status is documented as "an e2e_status": the DBC's value table and e2e.h must
// agree, or the ECU would report one status and the host print another.
static_assert(ecu_status_sensor_e2e_status_count == 7);
static_assert(static_cast<uint8_t>(ecu_status_sensor_e2e_status::initial) ==
              static_cast<uint8_t>(e2e_status::initial));
static_assert(static_cast<uint8_t>(ecu_status_sensor_e2e_status::ok) == static_cast<uint8_t>(e2e_status::ok));
static_assert(static_cast<uint8_t>(ecu_status_sensor_e2e_status::repeated) ==
              static_cast<uint8_t>(e2e_status::repeated));
static_assert(static_cast<uint8_t>(ecu_status_sensor_e2e_status::ok_some_lost) ==
              static_cast<uint8_t>(e2e_status::ok_some_lost));
static_assert(static_cast<uint8_t>(ecu_status_sensor_e2e_status::wrong_sequence) ==
              static_cast<uint8_t>(e2e_status::wrong_sequence));
static_assert(static_cast<uint8_t>(ecu_status_sensor_e2e_status::no_new_data) ==
              static_cast<uint8_t>(e2e_status::no_new_data));
static_assert(static_cast<uint8_t>(ecu_status_sensor_e2e_status::wrong_crc) ==
              static_cast<uint8_t>(e2e_status::wrong_crc));

}  // namespace

codec_status signal_phys_to_raw(const signal_desc& sig, double value, bool allow_none, int64_t* raw) {
  if (value != value) return codec_status::not_a_number;
  const double scaled = (value - sig.offset) / sig.factor;
  // Bound before converting: casting an out-of-range double (or an infinity) to int64 is undefined.
  constexpr double limit = 1099511627776.0;  // 2^40, far beyond any 32-bit raw value
  if (!(scaled > -limit && scaled < limit)) return codec_status::out_of_range;
  const int64_t r = round_to_int64(scaled);
  if (allow_none && sig.none_raw >= 0 && r == sig.none_raw) {
    *raw = r;
    return codec_status::ok;
  }
  if (r < sig.raw_min || r > sig.raw_max) return codec_status::out_of_range;
  *raw = r;
  return codec_status::ok;
}

double signal_raw_to_phys(const signal_desc& sig, int64_t raw) {
  return static_cast<double>(raw) * sig.factor + sig.offset;
}

codec_status encode_message(uint32_t id, const double* values, size_t value_count, can_frame* frame) {
  if (values == nullptr || frame == nullptr) return codec_status::null_pointer;
  const message_desc* msg = find_message(id);
  if (msg == nullptr) return codec_status::unknown_message;
  if (value_count != msg->signal_count) return codec_status::wrong_value_count;
  // Scale and check everything before writing anything: a failed encode leaves *frame untouched.
  int64_t raws[max_signals_per_message] = {};
  for (size_t i = 0; i < msg->signal_count; ++i) {
    if (msg->e2e && i == 0) continue;  // the CRC is computed, not given
    const codec_status st =
        signal_phys_to_raw(signal_table[msg->first_signal + i], values[i], true, &raws[i]);
    if (st != codec_status::ok) return st;
  }
  can_frame out{};
  out.id = msg->id;
  out.dlc = msg->dlc;
  for (size_t i = 0; i < msg->signal_count; ++i) {
    pack_raw(signal_table[msg->first_signal + i], static_cast<uint64_t>(raws[i]), out.data);
  }
  if (msg->e2e && !e2e_protect(&out, msg->data_id, static_cast<uint8_t>(raws[1]))) {
    return codec_status::out_of_range;  // unreachable: the counter passed its 0..14 range check
  }
  *frame = out;
  return codec_status::ok;
}

codec_status decode_message(const can_frame& frame, double* values, size_t value_count) {
  if (values == nullptr) return codec_status::null_pointer;
  const message_desc* msg = find_message(frame.id);
  if (msg == nullptr) return codec_status::wrong_id;
  if (frame.dlc != msg->dlc) return codec_status::wrong_dlc;
  if (value_count != msg->signal_count) return codec_status::wrong_value_count;
  double out[max_signals_per_message] = {};
  for (size_t i = 0; i < msg->signal_count; ++i) {
    const signal_desc& sig = signal_table[msg->first_signal + i];
    const int64_t raw = unpack_raw(sig, frame.data);
    if (!signal_raw_valid(sig, raw)) return codec_status::raw_out_of_range;
    out[i] = signal_raw_to_phys(sig, raw);
  }
  for (size_t i = 0; i < msg->signal_count; ++i) values[i] = out[i];
  return codec_status::ok;
}

rx_result message_rx_check(message_rx* rx, const can_frame& frame, double* values, size_t value_count) {
  const message_desc* m = find_message(frame.id);
  if (m == nullptr || rx == nullptr)
    return rx_result{rx_verdict::unknown_id, nullptr, e2e_status::ok, codec_status::ok};
  rx_result r = message_rx_check_frame(rx, frame, static_cast<size_t>(m - message_table));
  if (r.verdict != rx_verdict::accepted) return r;
  double scratch[max_signals_per_message];
  double* out = values != nullptr ? values : scratch;
  const size_t count = values != nullptr ? value_count : max_signals_per_message;
  r.codec = decode_message(frame, out, count < m->signal_count ? count : m->signal_count);
  if (r.codec != codec_status::ok) r.verdict = rx_verdict::bad_value;
  return r;
}

}  // namespace cpsdrive::fw
