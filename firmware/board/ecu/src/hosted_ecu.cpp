// cpsdrive::board the hosted ECU runner (hosted_ecu.hpp).
#include "cpsdrive/board/hosted_ecu.hpp"

namespace cpsdrive::board {

hosted_ecu::hosted_ecu(ecu_board& board) : board_(board), cpu_(board.bus()) {
  cpu_.connect_irq(&board.cpu_irq());
  cpu_.set_interrupt_handler([] { fw::ecu_app_irq(fw::ecu_app_instance()); });
}

void hosted_ecu::run_until(cycles t) {
  cpu_.run([&] {
    while (board_.bus().now() < t) {
      if (!booted_ || board_.wdt().reset_requested()) {
        if (booted_) {
          board_.wdt().clear_reset_request();
          board_.reset();
        }
        *fw::ecu_app_instance() = fw::ecu_app{};  // power-on: the firmware's RAM starts as zeros
        (void)cpu_.irq_save_disable();            // out of reset, interrupts are off
        fw::ecu_app_init(fw::ecu_app_instance());
        booted_ = true;
        ++boots_;
        continue;
      }
      if (stalled_) {
        // A main loop that never comes round: interrupts are still served, nothing else runs.
        cpu_.spend(1000);
        continue;
      }
      fw::ecu_app_poll(fw::ecu_app_instance());
      cpu_.set_max_sleep(t - board_.bus().now());
      if (board_.bus().now() < t) fw::ecu_app_idle(fw::ecu_app_instance());
    }
  });
}

}  // namespace cpsdrive::board
