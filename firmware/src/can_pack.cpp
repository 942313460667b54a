// cpsdrive::fw integer-only part of the message set's codec: the compile-time checks of the generated
// tables, bit packing, lookup and names. No floating point at run time (compiled with
// -mgeneral-regs-only where the compiler has it, see firmware/CMakeLists.txt). See can_messages.h.
#include "cpsdrive/fw/can_messages.h"

namespace cpsdrive::fw {
namespace {

// ---------------------------------------------------------------- compile-time checks of the tables
// The generator (firmware/can/gen_can_db.py) refuses a DBC that breaks these rules; checking the
// generated tables again here means a hand edit of generated code, or a generator bug, stops the build
// for the host and the rv32 build alike, before any test runs.

constexpr bool str_equal(const char* a, const char* b) {
  while (*a != '\0' && *a == *b) {
    ++a;
    ++b;
  }
  return *a == *b;
}

constexpr bool is_multiple_of_factor(double value, double offset, double factor) {
  const double steps = (value - offset) / factor;
  const double diff = steps - static_cast<double>(round_to_int64(steps));
  return diff < 1e-6 && diff > -1e-6;
}

constexpr uint64_t signal_mask(const signal_desc& sig) {
  // Intel layout only; Motorola signals are checked for fit by tests (none is used yet).
  const uint64_t bits = sig.length >= 64 ? ~uint64_t{0} : ((uint64_t{1} << sig.length) - 1u);
  return bits << sig.start_bit;
}

constexpr bool signal_fits(const signal_desc& sig, uint8_t dlc) {
  if (sig.length < 1 || sig.length > 32 || sig.factor <= 0.0 || sig.min > sig.max) return false;
  if (sig.order == byte_order::intel && sig.start_bit + sig.length > dlc * 8) return false;
  if (!is_multiple_of_factor(sig.min, sig.offset, sig.factor)) return false;
  if (!is_multiple_of_factor(sig.max, sig.offset, sig.factor)) return false;
  const int64_t lo = sig.is_signed ? -(int64_t{1} << (sig.length - 1)) : 0;
  const int64_t hi = sig.is_signed ? (int64_t{1} << (sig.length - 1)) - 1 : (int64_t{1} << sig.length) - 1;
  if (sig.raw_min != round_to_int64((sig.min - sig.offset) / sig.factor)) return false;
  if (sig.raw_max != round_to_int64((sig.max - sig.offset) / sig.factor)) return false;
  if (signal_raw_min(sig) < lo || signal_raw_max(sig) > hi) return false;
  if (sig.none_raw >= 0 && (sig.none_raw > hi || sig.none_raw <= signal_raw_max(sig))) return false;
  return true;
}

constexpr bool tables_consistent() {
  size_t next_signal = 0;
  for (size_t m = 0; m < message_count; ++m) {
    const message_desc& msg = message_table[m];
    if (msg.id > can_max_std_id || msg.dlc > can_max_dlc || msg.signal_count > max_signals_per_message) {
      return false;
    }
    if (msg.first_signal != next_signal) return false;  // messages cover the signal table in order
    next_signal += msg.signal_count;
    for (size_t n = 0; n < m; ++n) {
      if (message_table[n].id == msg.id || str_equal(message_table[n].name, msg.name)) return false;
    }
    if (msg.e2e != (msg.data_id != 0)) return false;
    uint64_t used = 0;
    for (size_t i = 0; i < msg.signal_count; ++i) {
      const signal_desc& sig = signal_table[msg.first_signal + i];
      if (sig.message_id != msg.id || !signal_fits(sig, msg.dlc)) return false;
      if ((used & signal_mask(sig)) != 0) return false;  // overlap
      used |= signal_mask(sig);
      for (size_t j = 0; j < i; ++j) {
        if (str_equal(signal_table[msg.first_signal + j].name, sig.name)) return false;
      }
    }
    if (msg.e2e) {
      const signal_desc& crc = signal_table[msg.first_signal];
      const signal_desc& counter = signal_table[msg.first_signal + 1];
      if (!str_equal(crc.name, "crc") || crc.start_bit != e2e_crc_byte * 8 || crc.length != 8) return false;
      if (!str_equal(counter.name, "alive_counter") || counter.start_bit != e2e_counter_byte * 8 ||
          counter.length != 4 || counter.max != e2e_counter_max) {
        return false;
      }
    }
  }
  // The observation indices are 0..observation_signal_count-1, once each, in observation_signals order.
  size_t observed = 0;
  for (size_t i = 0; i < signal_count; ++i) observed += signal_table[i].observation_index >= 0 ? 1u : 0u;
  if (observed != observation_signal_count) return false;
  for (size_t k = 0; k < observation_signal_count; ++k) {
    if (signal_table[observation_signals[k]].observation_index != static_cast<int8_t>(k)) return false;
  }
  return next_signal == signal_count;
}
static_assert(tables_consistent(), "cpsdrive CAN message tables are inconsistent");

}  // namespace

// ---------------------------------------------------------------- raw bit access
void pack_raw(const signal_desc& sig, uint64_t raw, uint8_t* data) {
  if (sig.order == byte_order::intel) {
    for (unsigned i = 0; i < sig.length; ++i) {
      const unsigned pos = sig.start_bit + i;
      const uint8_t mask = static_cast<uint8_t>(1u << (pos % 8));
      if (((raw >> i) & 1u) != 0) {
        data[pos / 8] = static_cast<uint8_t>(data[pos / 8] | mask);
      } else {
        data[pos / 8] = static_cast<uint8_t>(data[pos / 8] & ~mask);
      }
    }
    return;
  }
  // Motorola (DBC @0): start bit is the MSB; walk towards the LSB in the DBC's sawtooth numbering.
  unsigned pos = sig.start_bit;
  for (unsigned k = 0; k < sig.length; ++k) {
    const unsigned i = sig.length - 1u - k;
    const uint8_t mask = static_cast<uint8_t>(1u << (pos % 8));
    if (((raw >> i) & 1u) != 0) {
      data[pos / 8] = static_cast<uint8_t>(data[pos / 8] | mask);
    } else {
      data[pos / 8] = static_cast<uint8_t>(data[pos / 8] & ~mask);
    }
    pos = (pos % 8 == 0) ? pos + 15u : pos - 1u;
  }
}

int64_t unpack_raw(const signal_desc& sig, const uint8_t* data) {
  uint64_t raw = 0;
  if (sig.order == byte_order::intel) {
    for (unsigned i = 0; i < sig.length; ++i) {
      const unsigned pos = sig.start_bit + i;
      raw |= static_cast<uint64_t>((data[pos / 8] >> (pos % 8)) & 1u) << i;
    }
  } else {
    unsigned pos = sig.start_bit;
    for (unsigned k = 0; k < sig.length; ++k) {
      raw = (raw << 1) | static_cast<uint64_t>((data[pos / 8] >> (pos % 8)) & 1u);
      pos = (pos % 8 == 0) ? pos + 15u : pos - 1u;
    }
  }
  if (sig.is_signed && sig.length < 64 && ((raw >> (sig.length - 1u)) & 1u) != 0) {
    raw |= ~uint64_t{0} << sig.length;  // sign extension
  }
  return static_cast<int64_t>(raw);
}

// ---------------------------------------------------------------- lookup and names
const message_desc* find_message(uint32_t id) {
  for (size_t m = 0; m < message_count; ++m) {
    if (message_table[m].id == id) return &message_table[m];
  }
  return nullptr;
}

const char* node_name(node n) {
  return n == node::host ? "HOST" : "ECU";
}

const char* codec_status_name(codec_status status) {
  switch (status) {
    case codec_status::ok:
      return "OK";
    case codec_status::null_pointer:
      return "NULL_POINTER";
    case codec_status::out_of_range:
      return "OUT_OF_RANGE";
    case codec_status::not_a_number:
      return "NOT_A_NUMBER";
    case codec_status::wrong_id:
      return "WRONG_ID";
    case codec_status::wrong_dlc:
      return "WRONG_DLC";
    case codec_status::raw_out_of_range:
      return "RAW_OUT_OF_RANGE";
    case codec_status::unknown_message:
      return "UNKNOWN_MESSAGE";
    case codec_status::wrong_value_count:
      return "WRONG_VALUE_COUNT";
  }
  return "UNKNOWN_CODEC_STATUS";
}

}  // namespace cpsdrive::fw
