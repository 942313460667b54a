// cpsdrive::fw vehicle CAN message set: the host <-> ECU contract, one definition for both sides.
// firmware/can/cpsdrive.dbc is that definition: the tables, the value-table enums, the raw and physical
// message structs and their encode/decode functions are generated from it at build time into
// cpsdrive/fw/can_db.h (firmware/can/gen_can_db.py). This header adds what is not per message: the
// generic table-driven layer (tools: can-encode, can-monitor) and the names the rest of the project
// uses for some value tables. docs/can-messages.md has the tables and the design.
//
// Freestanding C-style C++ (C headers only, no heap, no exceptions, no virtual calls) so the same
// code builds for the host and for the bare-metal rv32 soft MCU.
//
// Two paths per message: encode_<msg>_raw / decode_<msg>_raw on <msg>_raw (the wire's integers; no
// floating point, the firmware's path) and encode_<msg> / decode_<msg> on <msg> (physical values in
// float, scaled and rounded, then the raw path; the host's path).
//
// Range rule: a physical value is accepted when its rounded raw value lies in [raw_min, raw_max]; min
// and max are multiples of the factor (the generator checks it), so this is "min - factor/2 < value <
// max + factor/2" and a float that is the nearest float to max (e.g. 0.1f > 0.1) still encodes. NaN is
// rejected as not_a_number, infinities as out_of_range. A failed encode leaves the frame untouched.
//
// E2E: SENSOR_* and ACTUATION carry the CRC in byte 0 and the alive counter in the low nibble of
// byte 1 (see e2e.h). encode_<msg> writes both. decode_<msg> does not verify them: that needs the
// receiver's state; receive() of can_rx.h checks id, length, E2E and ranges in one call. All SENSOR_*
// frames of control step k carry the same counter (k mod 15): the ECU assembles the observation of
// step k from the frames whose counters match, and ACTUATION answers step k with that counter.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "cpsdrive/fw/can_db.h"
#include "cpsdrive/fw/can_desc.h"
#include "cpsdrive/fw/can_frame.h"
#include "cpsdrive/fw/e2e.h"

namespace cpsdrive::fw {

// E2E DataIDs are 0x4000 | CAN id (DBC attribute E2EDataID), so both DataID bytes are non-trivial and
// no two messages share one.
inline constexpr uint16_t e2e_data_id_base = 0x4000;

// nullptr when the id is not in the set.
const message_desc* find_message(uint32_t id);
const char* node_name(node n);  // "HOST" / "ECU", as in the DBC's BU_

// ---------------------------------------------------------------- project names of value tables
using fault_code = fault_codes_last_fault;
using ecu_state = ecu_status_ecu_state;
inline constexpr actuation_gear_request gear_request_auto = actuation_gear_request::automatic;
// FAULT_CODES.active_faults: bit n set <=> fault_code n is active (bit 0, "none", is never set).
inline constexpr uint32_t fault_bit(fault_code code) {
  return 1u << static_cast<uint8_t>(code);
}
// ECU_STATUS.sensor_e2e_status carries an e2e_status (can_messages.cpp checks that the values agree).
inline constexpr ecu_status_sensor_e2e_status to_status_signal(e2e_status s) {
  return static_cast<ecu_status_sensor_e2e_status>(static_cast<uint8_t>(s));
}
// What decode_sensor_gap writes to gap_m when there is no vehicle ahead (the signal's max).
inline constexpr float gap_none_decoded_m = static_cast<float>(signal_table[sig_sensor_gap_gap].max);

// ---------------------------------------------------------------- generic, table-driven layer
// values[i] is the physical value of the message's i-th signal in table order. For an E2E message
// values[0] (crc) is ignored and the crc is computed; values[1] is the alive counter. A signal's none
// value is accepted as its physical equivalent (raw * factor + offset).
codec_status encode_message(uint32_t id, const double* values, size_t value_count, can_frame* frame);
// Checks id and DLC, unpacks every signal; does not verify the E2E CRC (see the top of this file).
codec_status decode_message(const can_frame& frame, double* values, size_t value_count);

}  // namespace cpsdrive::fw
