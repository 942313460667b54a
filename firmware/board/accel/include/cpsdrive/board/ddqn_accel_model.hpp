// cpsdrive::board the DDQN accelerator IP as the board sees it: the Vitis HLS ap_ctrl_hs AXI4-Lite
// control block of ddqn_top (register map: firmware/drivers/accel/.../xddqn_top_hw.h), its six BRAM
// ports behind AXI BRAM controller windows, and its AXI master port (the weight image) on the board
// bus. The hardware behind the registers is the hls/ kernel itself in C-simulation
// (hls::ddqn_execute on a network state of the model's own, so several boards can live in one
// process), and an operation takes the time the kernel's analytic FPGA estimate gives
// (hls_tools/fpga_estimate.hpp, at fw::board::accel_hz) converted to board cycles.
//
// ap_ctrl_hs semantics modelled: ap_start accepted when idle (inputs and BRAM contents sampled then);
// ap_idle low while running; at completion ap_done and ap_ready set (both clear when the control
// register is read), the output registers and their ap_vld bits updated, ISR bits set for the enabled
// IER sources, the interrupt line = GIE && (ISR & IER); auto_restart starts the next run at once.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "cpsdrive/board/board_bus.hpp"
#include "cpsdrive/board/peripheral.hpp"

namespace cpsdrive::board {

// One BRAM port's memory behind an AXI BRAM controller: plain bytes, little-endian.
class bram_window final : public peripheral {
 public:
  bram_window(const char* name, std::uint32_t bytes) : name_(name), data_(bytes, 0) {}
  const char* name() const override { return name_; }
  std::uint32_t read(std::uint32_t offset, unsigned bytes) override;
  void write(std::uint32_t offset, std::uint32_t value, unsigned bytes) override;
  std::uint32_t size() const noexcept { return static_cast<std::uint32_t>(data_.size()); }
  const std::uint8_t* data() const noexcept { return data_.data(); }

 private:
  const char* name_;
  std::vector<std::uint8_t> data_;
};

class ddqn_accel_model final : public peripheral {
 public:
  enum bram_port : unsigned { state = 0, next_state, action, reward, done, expert, n_ports };

  // `master` is the bus the AXI master port reads the weight image from (and STORE_WEIGHTS writes to).
  explicit ddqn_accel_model(board_bus& master);
  ~ddqn_accel_model() override;

  const char* name() const override { return "ddqn_accel"; }
  std::uint32_t read(std::uint32_t offset, unsigned bytes) override;
  void write(std::uint32_t offset, std::uint32_t value, unsigned bytes) override;
  void advance_to(cycles now) override;
  cycles next_event() const override;
  void reset() override;

  // Maps the control block and the six BRAM windows at the board's addresses (fw::board).
  void map_on(board_bus& bus);
  bram_window& bram(bram_port p) { return *brams_[p]; }
  const irq_line& irq() const noexcept { return irq_; }

  // Board cycles an operation takes (the FPGA estimate at accel_hz, rounded up to cpu cycles).
  static cycles latency(std::uint32_t op, std::uint32_t batch_size, std::uint32_t image_words);

  // Fault injection: a stalled core accepts ap_start and never finishes (a hung accelerator).
  void set_stalled(bool stalled) noexcept { stalled_ = stalled; }
  std::uint64_t runs_started() const noexcept { return runs_started_; }
  std::uint64_t runs_completed() const noexcept { return runs_completed_; }
  std::uint64_t master_bus_errors() const noexcept { return master_errors_; }

 private:
  struct kernel;  // the hls network state and call buffers (hls types stay out of this header)
  void start();
  void complete();
  void update_irq();

  board_bus& master_;
  std::unique_ptr<kernel> k_;
  std::array<std::unique_ptr<bram_window>, n_ports> brams_;
  irq_line irq_;
  // Registers.
  std::array<std::uint32_t, 0x40> words_{};  // the scalar input data words, by offset / 4
  bool running_ = false, done_ = false, ready_ = false, auto_restart_ = false, start_pending_ = false;
  std::uint32_t gie_ = 0, ier_ = 0, isr_ = 0;
  std::uint32_t action_out_ = 0, status_out_ = 0, used_out_ = 0;
  std::uint64_t loss_out_ = 0, margin_loss_out_ = 0;
  bool action_vld_ = false, status_vld_ = false, loss_vld_ = false, margin_vld_ = false, used_vld_ = false;
  std::array<std::uint32_t, 9> q_out_{};
  // The run in flight: outputs computed at start (the kernel sampled its inputs then), shown at done.
  cycles done_at_ = never;
  std::uint32_t run_op_ = 0;
  bool stalled_ = false;
  std::uint64_t runs_started_ = 0, runs_completed_ = 0, master_errors_ = 0;
};

}  // namespace cpsdrive::board
