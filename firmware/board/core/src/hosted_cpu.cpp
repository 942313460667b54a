// cpsdrive::board the processor model of the hosted firmware build, and the hal hooks that the
// firmware's register accesses call (hosted_cpu.hpp, cpsdrive/fw/hal/mmio.h, cpu.h).
#include "cpsdrive/board/hosted_cpu.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace cpsdrive::board {
namespace {
thread_local hosted_cpu* current_cpu = nullptr;

hosted_cpu& require_cpu(const char* what) {
  if (!current_cpu) {
    // A firmware routine ran outside hosted_cpu::run: there is no hardware to answer it.
    std::fprintf(stderr, "cpsdrive board: firmware %s outside a board (no hosted_cpu::run on this thread)\n",
                 what);
    std::abort();
  }
  return *current_cpu;
}
}  // namespace

hosted_cpu::hosted_cpu(board_bus& bus, cycles access_cycles) : bus_(bus), access_cycles_(access_cycles) {}

hosted_cpu::~hosted_cpu() {
  if (current_cpu == this) current_cpu = nullptr;
}

hosted_cpu* hosted_cpu::current() noexcept {
  return current_cpu;
}

void hosted_cpu::run(const std::function<void()>& fn) {
  hosted_cpu* previous = current_cpu;
  current_cpu = this;
  try {
    fn();
  } catch (...) {
    current_cpu = previous;
    throw;
  }
  current_cpu = previous;
}

std::uint32_t hosted_cpu::mmio_read(std::uint32_t addr, unsigned bytes) {
  ++accesses_;
  bus_.advance_to(bus_.now() + access_cycles_);
  std::uint32_t v = 0;
  if (!bus_.read(addr, bytes, &v)) ++bus_errors_;
  take_pending_interrupt();
  return v;
}

void hosted_cpu::mmio_write(std::uint32_t addr, std::uint32_t value, unsigned bytes) {
  ++accesses_;
  bus_.advance_to(bus_.now() + access_cycles_);
  if (!bus_.write(addr, value, bytes)) ++bus_errors_;
  take_pending_interrupt();
}

std::uint32_t hosted_cpu::irq_save_disable() {
  const std::uint32_t old = enabled_ ? 8u : 0u;  // the mstatus.MIE bit, as on rv32
  enabled_ = false;
  return old;
}

void hosted_cpu::irq_restore(std::uint32_t state) {
  enabled_ = (state & 8u) != 0;
  take_pending_interrupt();
}

void hosted_cpu::wait_for_interrupt() {
  if (external_ && external_->level()) {
    take_pending_interrupt();
    return;
  }
  const cycles now = bus_.now();
  const cycles wake = std::min(bus_.next_event(), now + max_sleep_);
  bus_.advance_to(std::max(wake, now + 1));
  take_pending_interrupt();
}

void hosted_cpu::spend(cycles n) {
  // Event by event, so an interrupt that falls due on the way is taken when it does, as it would be
  // between the instructions this time stands for.
  const cycles until = bus_.now() + n;
  while (bus_.now() < until) {
    bus_.advance_to(std::max(std::min(bus_.next_event(), until), bus_.now() + 1));
    take_pending_interrupt();
  }
}

void hosted_cpu::take_pending_interrupt() {
  // Level-triggered: the handler runs until the sources are quiet (it clears them), as a core
  // re-enters the trap while the line stays high. The bound stops a handler that never clears
  // its source from hanging the host; the firmware's own tests would see the storm in the count.
  for (int guard = 0; guard < 64; ++guard) {
    if (!enabled_ || in_handler_ || !external_ || !handler_ || !external_->level()) return;
    in_handler_ = true;
    enabled_ = false;
    ++interrupts_taken_;
    handler_();
    enabled_ = true;
    in_handler_ = false;
  }
}

}  // namespace cpsdrive::board

extern "C" std::uint32_t cpsdrive_fw_mmio_read(std::uint32_t addr, unsigned bytes) {
  return cpsdrive::board::require_cpu("register read").mmio_read(addr, bytes);
}
extern "C" void cpsdrive_fw_mmio_write(std::uint32_t addr, std::uint32_t value, unsigned bytes) {
  cpsdrive::board::require_cpu("register write").mmio_write(addr, value, bytes);
}
extern "C" std::uint32_t cpsdrive_fw_irq_save_disable(void) {
  return cpsdrive::board::require_cpu("irq_save_disable").irq_save_disable();
}
extern "C" void cpsdrive_fw_irq_restore(std::uint32_t state) {
  cpsdrive::board::require_cpu("irq_restore").irq_restore(state);
}
extern "C" void cpsdrive_fw_wait_for_interrupt(void) {
  cpsdrive::board::require_cpu("wait_for_interrupt").wait_for_interrupt();
}
