// cpsdrive::host::hil the host's side of the bus to the ECU, as the lockstep needs it: send a step's
// frames, then wait for the answer until a deadline. Two implementations: socketcan_link (the ECU is
// another process, cpsdrive-ecu, on vcan0 or a real interface; wall time) and inproc_link (the ECU
// runs in this process on the in-process bus; board time, deterministic). The session (hil_session)
// decides what an answer is; the link only moves frames and keeps time. Part of host/.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <span>
#include <string>

#include "cpsdrive/fw/can_frame.h"

namespace cpsdrive::host::hil {

// Called for every frame the host receives while it waits; returns true when that frame is the answer
// the wait is for (then exchange returns). t: the frame's arrival on the link's clock.
using frame_sink = std::function<bool(const fw::can_frame& f, std::chrono::nanoseconds t)>;

struct exchange_result {
  bool answered = false;
  std::chrono::nanoseconds sent_at{};      // the link's clock just before the first frame went out
  std::chrono::nanoseconds answered_at{};  // the answer's arrival (valid when answered)
};

class ecu_link {
 public:
  virtual ~ecu_link() = default;
  virtual std::string name() const = 0;
  // The link's clock: wall time (CLOCK_REALTIME, as candump stamps frames) or board time since start.
  virtual std::chrono::nanoseconds now() = 0;
  // Sends `frames` in order, then hands every received frame to `sink` until it accepts one or
  // `deadline` has passed since the frames were sent.
  virtual exchange_result exchange(std::span<const fw::can_frame> frames, std::chrono::microseconds deadline,
                                   const frame_sink& sink) = 0;
  // Frames only, no answer awaited (heartbeats while waiting for the ECU to come up): receives for
  // `duration`, handing frames to sink (true from it ends the wait early).
  virtual void listen(std::chrono::microseconds duration, const frame_sink& sink) = 0;
  // Waits until the link's clock reaches t (pacing, the rest of a control period); frames that arrive
  // meanwhile go to sink.
  virtual void wait_until(std::chrono::nanoseconds t, const frame_sink& sink) = 0;
};

}  // namespace cpsdrive::host::hil
