// cpsdrive::host::hil the floor a HIL step is measured against: a raw SocketCAN ping-pong in the shape
// of a control step. Two processes (as host and ECU are), each with a plain blocking CAN_RAW socket (no
// Boost, no codec, no board): the "host" writes five 8-byte frames (the ids of the SENSOR set) and waits for
// one answer (the id of ACTUATION); the "echo" reads the five and writes the answer at once. Timed exactly as
// hil_session times a step: CLOCK_REALTIME read before the first write, to the answer's kernel receive
// timestamp (SO_TIMESTAMPNS). Part of host/.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace cpsdrive::host::hil {

// Round-trip times in nanoseconds, `round_trips` of them after `warmup` unrecorded ones. Throws
// std::system_error naming the interface, or std::runtime_error when the echo stops answering.
std::vector<std::int64_t> raw_step_ping_pong(const std::string& interface, int round_trips, int warmup);

}  // namespace cpsdrive::host::hil
