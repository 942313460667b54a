// Test helpers of the ECU board tests: the committed network's bytes, the far end of the CAN bus (what
// the ECU transmitted, decoded), and the host side of a control step (the five SENSOR frames of step k
// delivered one frame time apart to any runner: hosted_ecu or rv32_ecu).
#pragma once

#include <catch2/catch.hpp>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "../app/sensor_script.hpp"
#include "cpsdrive/board/ecu_board.hpp"
#include "cpsdrive/fw/board_map.h"

namespace cpsdrive::board::test {

inline constexpr cycles ms = fw::board::cpu_hz / 1000;
inline constexpr cycles frame_gap = 300 * fw::board::cpu_hz / 1000000;  // a frame at 500 kbit/s: ~230 us

inline std::vector<std::uint8_t> weights(const char* name = "default16.img") {
  std::ifstream in(std::string(CPSDRIVE_SOURCE_DIR "/host/weights/") + name, std::ios::binary);
  REQUIRE(in.good());
  return {std::istreambuf_iterator<char>(in), {}};
}

// The other end of the CAN bus: records what the ECU transmits.
struct wire final : can_wire {
  std::vector<fw::can_frame> frames;
  void transmit(const fw::can_frame& f, cycles) override { frames.push_back(f); }
  std::vector<fw::actuation_raw> actuations() const {
    std::vector<fw::actuation_raw> out;
    for (const auto& f : frames) {
      fw::actuation_raw a{};
      if (f.id == fw::msg_id_actuation && fw::decode_actuation_raw(f, &a) == fw::codec_status::ok)
        out.push_back(a);
    }
    return out;
  }
  std::vector<fw::fault_codes_raw> faults() const {
    std::vector<fw::fault_codes_raw> out;
    for (const auto& f : frames) {
      fw::fault_codes_raw c{};
      if (f.id == fw::msg_id_fault_codes && fw::decode_fault_codes_raw(f, &c) == fw::codec_status::ok)
        out.push_back(c);
    }
    return out;
  }
};

// Control step k at k * 20 ms: its SENSOR frames, one frame time apart.
template <class Runner>
void send_step(ecu_board& board, Runner& ecu, std::uint32_t k, const fw::test::scene& s = {}) {
  ecu.run_until(cycles{k} * 20 * ms);
  for (const fw::can_frame& f : fw::test::sensor_frames(s, k)) {
    board.can().deliver(f);
    board.bus().refresh();
    ecu.run_for(frame_gap);
  }
}

}  // namespace cpsdrive::board::test
