// cpsdrive::host::ecu the ECU as one node of a HIL run: the assembled board (board::ecu_board) with the
// firmware running natively on it (board::hosted_ecu), its CAN controller wired to whatever carries
// frames (a can_wire: a SocketCAN socket in cpsdrive-ecu, the in-process bus in `cpsdrive hil --bus
// inproc`), and the wheel's encoder and the IMU driven by the vehicle.
//
// The vehicle's signals. On the car, the encoder and the IMU are wired to the board, not carried on
// CAN. A HIL rig drives those wires from the simulator; here the only link between the processes is
// the CAN bus, so the node takes the wheel position and the motion from the SENSOR_ENCODER_IMU frames
// it receives (the values the host publishes for the same instant), after its own checked receive
// (an injected or corrupted frame does not move the wheel): the encoder's wheel turns at the last
// step's rate and is put right to the frame's count (unwrapped from its 16 bits) at each frame; the IMU
// samples the frame's yaw rate and accelerations. The rate assumes the car's 50 Hz: in a run faster
// than real time the board's clock and the car's differ, and so do speeds measured on the board.
//
// Time is board time (CPU cycles at fw::board::cpu_hz). The caller moves it: run_until(), deliver() at
// now(). One ecu_node per thread (the firmware has one static instance). Part of host/.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "cpsdrive/board/ecu_board.hpp"
#include "cpsdrive/board/hosted_ecu.hpp"
#include "cpsdrive/fw/can_rx.h"

namespace cpsdrive::host::ecu {

// The weight image file's bytes, checked as the accelerator would check them (magic, layout of the
// firmware's network, length, CRC, values). Throws std::runtime_error naming the file and the problem:
// a corrupt image, or one of another network (the paper's 12 inputs: the board's accelerator is built
// for 16).
std::vector<std::uint8_t> read_checked_weights(const std::filesystem::path& path);

// Which of the board's peripherals are the Verilated RTL (rtl/, board/cosim) instead of the C++ model.
// The RTL is clocked cycle by cycle, so a board with it runs slower than the wall clock (docs/rtl.md).
struct ecu_devices {
  bool rtl_uart = false;
  bool rtl_encoder = false;
  bool rtl_gpio = false;
  bool any_rtl() const noexcept { return rtl_uart || rtl_encoder || rtl_gpio; }
};
// "uart", "qei", "gpio", comma-separated, or "all" / "none". Throws std::invalid_argument naming an
// unknown block.
ecu_devices parse_rtl_devices(const std::string& list);
// Whether this build has the RTL co-simulation (CPSDRIVE_RTL=ON).
bool rtl_available() noexcept;

struct ecu_node_stats {
  std::uint64_t delivered = 0;      // frames handed to the CAN controller
  std::uint64_t wheel_updates = 0;  // accepted SENSOR_ENCODER_IMU frames that moved the wheel
  std::uint64_t reset_presses = 0;  // the reset switch
};

class ecu_node {
 public:
  // wire: what carries the CAN controller's frames; nullptr when the caller attaches one to
  // board().can() itself (board_can_bridge does, and must then go before the node).
  // Throws std::runtime_error when devices asks for RTL this build does not have.
  ecu_node(std::vector<std::uint8_t> weights, board::can_wire* wire, const ecu_devices& devices = {});
  ecu_node(const ecu_node&) = delete;
  ecu_node& operator=(const ecu_node&) = delete;
  ~ecu_node();

  board::cycles now() const noexcept { return board_->bus().now(); }
  void run_until(board::cycles t);
  void run_for(board::cycles c) { run_until(now() + c); }
  // A frame off the bus, complete now (the controller filters it into its FIFO); also the vehicle's
  // signals when it is an accepted SENSOR_ENCODER_IMU.
  void deliver(const fw::can_frame& f);
  // True while the CAN controller holds a received frame the firmware has not read, or a frame it
  // has not finished transmitting: the board owes the bus an answer.
  bool can_busy();
  // Presses the board's reset switch, lets 2 ms pass (the firmware polls it), releases it.
  void press_reset_switch();
  // Appends the bytes the UART transmitted since the last call to out; returns how many.
  std::size_t take_uart(std::vector<std::uint8_t>& out);

  const fw::ecu_app& app() const noexcept { return runner_->app(); }
  board::ecu_board& board() noexcept { return *board_; }
  std::uint64_t boots() const noexcept { return runner_->boots(); }
  const ecu_node_stats& stats() const noexcept { return stats_; }

 private:
  void drive_vehicle_signals(const fw::can_frame& f);

  std::unique_ptr<board::ecu_board> board_;
  std::unique_ptr<board::hosted_ecu> runner_;
  fw::message_rx wheel_rx_{};
  bool wheel_known_ = false;
  std::uint16_t last_count_ = 0;
  std::int64_t wheel_counts_ = 0;  // unwrapped encoder counts (1024 edges per revolution)
  ecu_node_stats stats_{};
};

}  // namespace cpsdrive::host::ecu
