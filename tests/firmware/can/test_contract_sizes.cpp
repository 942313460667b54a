// One contract across the parts: the simulator's observation (sim/platoon_env.hpp: 16 features, the
// first 9 of them range beams) and its 9 discrete actions, the accelerator's network (hls ddqn_top:
// top_n_in inputs, top_n_actions outputs) and the CAN message set generated from the DBC (the signals
// with an ObservationIndex, the beam_<n> signals of SENSOR_BEAMS_*, the range of ACTUATION.action and
// its value table) must agree. The static_asserts stop the build when one side changes alone;
// tests/firmware/can/CMakeLists.txt compiles this file against mutated DBCs and overridden sizes and
// expects exactly that. The TEST_CASE repeats the checks at run time so the test also reports them.
#include <catch2/catch.hpp>

#include <cstddef>

#include "cpsdrive/fw/can_messages.h"
#include "cpsdrive/hls/ddqn_top.hpp"
#include "cpsdrive/sim/platoon_env.hpp"

// Overrides for the expected-failure tests: "what if sim or hls changed alone".
#ifndef CPSDRIVE_CONTRACT_SIM_ACTIONS
#define CPSDRIVE_CONTRACT_SIM_ACTIONS cpsdrive::sim::env_action_count
#endif
#ifndef CPSDRIVE_CONTRACT_HLS_INPUTS
#define CPSDRIVE_CONTRACT_HLS_INPUTS cpsdrive::hls::top_n_in
#endif

namespace {

namespace fw = cpsdrive::fw;

constexpr std::size_t sim_observation = cpsdrive::sim::observation_size;
constexpr std::size_t sim_beams = cpsdrive::sim::observation_beams;
constexpr std::size_t sim_actions = static_cast<std::size_t>(CPSDRIVE_CONTRACT_SIM_ACTIONS);
constexpr std::size_t hls_inputs = CPSDRIVE_CONTRACT_HLS_INPUTS;
constexpr std::size_t hls_actions = cpsdrive::hls::top_n_actions;

constexpr bool starts_with(const char* text, const char* prefix) {
  while (*prefix != '\0') {
    if (*text++ != *prefix++) return false;
  }
  return true;
}
// "beam_<digits>" -> the number, else -1.
constexpr long beam_number(const char* name) {
  if (!starts_with(name, "beam_") || name[5] == '\0') return -1;
  long n = 0;
  for (const char* p = name + 5; *p != '\0'; ++p) {
    if (*p < '0' || *p > '9') return -1;
    n = n * 10 + (*p - '0');
  }
  return n;
}
constexpr std::size_t can_beams() {
  std::size_t n = 0;
  for (const fw::message_desc& m : fw::message_table) {
    if (!starts_with(m.name, "SENSOR_BEAMS_")) continue;
    for (std::size_t i = 0; i < m.signal_count; ++i)
      n += beam_number(fw::signal_table[m.first_signal + i].name) >= 0;
  }
  return n;
}
// The beams open the observation, in order: observation element k < beams is beam_k.
constexpr bool can_beams_lead_the_observation() {
  if (fw::observation_signal_count < can_beams()) return false;
  for (std::size_t k = 0; k < can_beams(); ++k) {
    if (beam_number(fw::signal_table[fw::observation_signals[k]].name) != static_cast<long>(k)) return false;
  }
  return true;
}
constexpr const fw::signal_desc& action_signal = fw::signal_table[fw::sig_actuation_action];
constexpr std::size_t can_actions =
    static_cast<std::size_t>(action_signal.raw_max - action_signal.raw_min + 1);
constexpr std::size_t can_observation = fw::observation_signal_count;

static_assert(sim_observation == hls_inputs,
              "observation size: sim's observation != the accelerator's inputs");
static_assert(sim_observation == can_observation,
              "observation size: sim's observation != the DBC's ObservationIndex signals");
static_assert(sim_beams == can_beams(), "beam count: sim's beams != the DBC's beam_<n> signals");
static_assert(can_beams_lead_the_observation(),
              "beam count: the DBC's beams are not observation elements 0..n-1");
static_assert(sim_actions == hls_actions, "action count: sim's actions != the accelerator's outputs");
static_assert(sim_actions == can_actions, "action count: sim's actions != the range of ACTUATION.action");
static_assert(fw::actuation_action_count == can_actions,
              "action count: the value table of ACTUATION.action does not name every action");
static_assert(action_signal.raw_min == 0,
              "action count: ACTUATION.action must start at 0 (the network's index)");

}  // namespace

TEST_CASE("sim hls and the CAN message set agree on observation beams and actions", "[contract]") {
  CHECK(sim_observation == 16);
  CHECK(hls_inputs == sim_observation);
  CHECK(can_observation == sim_observation);
  CHECK(sim_beams == 9);
  CHECK(can_beams() == sim_beams);
  CHECK(can_beams_lead_the_observation());
  CHECK(sim_actions == 9);
  CHECK(hls_actions == sim_actions);
  CHECK(can_actions == sim_actions);
  CHECK(fw::actuation_action_count == sim_actions);
}
