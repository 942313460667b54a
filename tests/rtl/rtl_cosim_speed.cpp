// rtl_cosim_speed: how fast the ECU board runs with each choice of peripherals, side by side in one
// run: the firmware (hosted) on the assembled board for a stretch of board time with the wheel turning
// at the platoon's speed, timed on the wall clock. The RTL is clocked once per board cycle, so this is
// the figure behind `cpsdrive-ecu --time-scale` (docs/rtl.md).
//
// usage: rtl_cosim_speed WEIGHTS.img [BOARD_SECONDS]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "cpsdrive/fw/board_map.h"
#include "cpsdrive/host/ecu/ecu_node.hpp"

namespace ecu = cpsdrive::host::ecu;

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::fprintf(stderr, "usage: rtl_cosim_speed WEIGHTS.img [BOARD_SECONDS]\n");
    return 2;
  }
  const double board_seconds = argc == 3 ? std::atof(argv[2]) : 1.0;
  if (!(board_seconds > 0.0)) {
    std::fprintf(stderr, "rtl_cosim_speed: BOARD_SECONDS must be a positive number\n");
    return 2;
  }
  const auto weights = ecu::read_checked_weights(argv[1]);
  const auto cycles = static_cast<cpsdrive::board::cycles>(board_seconds * cpsdrive::fw::board::cpu_hz);
  double model_wall = 0.0;
  std::printf("%-10s %12s %14s %16s\n", "rtl", "wall_s", "board/wall", "vs_models");
  for (const char* choice : {"none", "uart", "qei", "gpio", "uart,qei", "all"}) {
    ecu::ecu_node node(weights, nullptr, ecu::parse_rtl_devices(choice));
    node.board().qei().set_velocity(18.4 * 1024);  // 18.4 revolutions per second: 35.8 m/s, 80 mph
    const auto t0 = std::chrono::steady_clock::now();
    node.run_for(cycles);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (model_wall == 0.0) model_wall = wall;
    std::printf("%-10s %12.3f %14.4f %16.1f\n", choice, wall, board_seconds / wall, wall / model_wall);
    std::fflush(stdout);
  }
  return 0;
}
