// Fuzz target: arbitrary CAN traffic and timing into the ECU's control logic (fw::ecu_core: the checked
// receive, step assembly, the integer observation, the safety monitor, the state machine, periodic
// frames). Input: byte 0 = flags (bit 0 safety monitor on, bit 1 the accelerator times out on some
// steps); then records of 12 bytes: the milliseconds to let pass first (1 byte, ticked one by one), id
// (2 bytes, little-endian, 11 bits), dlc (clamped to 8), 8 data bytes. The accelerator port answers a
// deterministic action computed from the observation. Properties: no crash or UB; every frame the ECU
// sends decodes with its own message's raw decode; an ACTUATION never answers more steps than were
// assembled and, when the policy drove, applies exactly the action table's command.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>

#include "cpsdrive/fw/app/ecu_core.h"
#include "cpsdrive/fw/can_messages.h"
#include "fuzz_check.hpp"

namespace fw = cpsdrive::fw;

namespace {

struct ports_state {
  bool timeouts = false;
  std::uint32_t steps_seen = 0;
  std::uint32_t actuations = 0;
  std::uint32_t last_action = 0;
};
ports_state g;

bool on_send(void*, const fw::can_frame* f) {
  const fw::message_desc* m = fw::find_message(f->id);
  FUZZ_CHECK(m != nullptr);
  double values[fw::max_signals_per_message] = {};
  const fw::codec_status st = fw::decode_message(*f, values, m->signal_count);
  if (st != fw::codec_status::ok)
    std::fprintf(stderr, "frame 0x%03x: %s\n", static_cast<unsigned>(f->id), fw::codec_status_name(st));
  FUZZ_CHECK(st == fw::codec_status::ok);
  if (f->id == fw::msg_id_actuation) {
    ++g.actuations;
    FUZZ_CHECK(g.actuations <= g.steps_seen);
    fw::actuation_raw a{};
    FUZZ_CHECK(fw::decode_actuation_raw(*f, &a) == fw::codec_status::ok);
    if (a.source == static_cast<std::uint8_t>(fw::actuation_source::policy)) {
      FUZZ_CHECK(a.action == g.last_action);
      const fw::ecu_action_levels levels{};
      std::int16_t s = 0, t = 0, b = 0;
      fw::ecu_action_controls(&levels, a.action, &s, &t, &b);
      FUZZ_CHECK(a.steer == s && a.throttle == t && a.brake == b);
    }
  }
  return true;
}

fw::ecu_infer_result on_infer(void*, const std::int16_t obs[fw::observation_elements], std::uint32_t* action,
                              std::uint32_t* cycles) {
  ++g.steps_seen;
  std::uint32_t h = 0;
  for (unsigned i = 0; i < fw::observation_elements; ++i) {
    FUZZ_CHECK(obs[i] >= -32768 && obs[i] <= 32767);
    h = h * 31u + static_cast<std::uint16_t>(obs[i]);
  }
  *cycles = 140;
  if (g.timeouts && (h & 7u) == 0) return fw::ecu_infer_timeout;
  *action = h % 9u;
  g.last_action = *action;
  return fw::ecu_infer_ok;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  g = ports_state{};
  g.timeouts = (data[0] & 2u) != 0;
  fw::ecu_config cfg{};
  cfg.safety_enabled = (data[0] & 1u) != 0;
  const fw::ecu_ports ports{nullptr, on_send, on_infer, nullptr};
  static fw::ecu_core ecu;  // large: not on the stack
  std::uint32_t now = 0;
  fw::ecu_core_init(&ecu, &cfg, &ports, now);
  fw::ecu_core_boot_done(&ecu, true, now);
  constexpr std::size_t record = 12;
  for (std::size_t at = 1; at + record <= size; at += record) {
    const std::uint8_t* r = data + at;
    for (unsigned k = 0; k < r[0]; ++k) fw::ecu_core_on_tick(&ecu, ++now);
    fw::can_frame frame{};
    frame.id =
        (static_cast<std::uint32_t>(r[1]) | static_cast<std::uint32_t>(r[2]) << 8) & fw::can_max_std_id;
    const std::uint8_t dlc = static_cast<std::uint8_t>(r[3] & 0x0Fu);
    frame.dlc = dlc > fw::can_max_dlc ? fw::can_max_dlc : dlc;
    std::memcpy(frame.data, r + 4, sizeof frame.data);
    fw::ecu_core_on_frame(&ecu, &frame, now);
    FUZZ_CHECK(static_cast<unsigned>(ecu.state) <= static_cast<unsigned>(fw::ecu_state::fault));
    FUZZ_CHECK(ecu.stats.actuations <= ecu.stats.steps);
  }
  return 0;
}
