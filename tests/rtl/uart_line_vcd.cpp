// uart_line_vcd: the firmware's UART driver sends a message through the Verilated RTL UART at
// 115200 8N1 while the RTL is traced to a VCD; writes the bytes the firmware sent to a second file.
// tests/rtl/sigrok_uart_check.py then has sigrok-cli's UART decoder read the RTL's `sout` from that
// VCD, an independent check of the waveform against the bytes.
//
// usage: uart_line_vcd VCD_OUT BYTES_OUT
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "cpsdrive/board/board_bus.hpp"
#include "cpsdrive/board/cosim/uart16550_rtl.hpp"
#include "cpsdrive/board/hosted_cpu.hpp"
#include "cpsdrive/fw/board_map.h"
#include "cpsdrive/fw/drivers/uart16550.h"
#include "cpsdrive/fw/hal/cpu.h"

namespace bd = cpsdrive::board;
namespace fw = cpsdrive::fw;

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: uart_line_vcd VCD_OUT BYTES_OUT\n";
    return 2;
  }
  bd::board_bus bus;
  bd::cosim::uart16550_rtl uart;
  bd::hosted_cpu cpu(bus);
  const std::uint32_t regs = fw::board::uart_base + fw::board::uart_reg_offset;
  bus.map(regs, uart.window_size(), uart);
  fw::uart16550 u{};
  const fw::uart16550_config cfg{{regs, fw::board::uart_reg_shift, 4}, fw::board::uart_hz, 115200};
  cpu.connect_irq(&uart.irq());
  cpu.set_interrupt_handler([&] { fw::uart16550_isr(&u); });

  // Every byte value's bit pattern matters to a decoder: text, the telemetry's 0x00 delimiter, 0xFF.
  std::string msg = "cpsdrive RTL UART -> sigrok\r\n";
  std::vector<std::uint8_t> data(msg.begin(), msg.end());
  for (int v : {0x00, 0xFF, 0x55, 0xAA, 0x01, 0x80}) data.push_back(static_cast<std::uint8_t>(v));

  bool ok = false;
  cpu.run([&] { ok = fw::uart16550_init(&u, &cfg); });
  if (!ok) {
    std::cerr << "uart_line_vcd: uart16550_init refused the configuration\n";
    return 1;
  }
  bus.advance_to(bus.now() + 20000);  // an idle line before the first start bit
  uart.start_trace(argv[1]);
  int wakeups = 0;
  cpu.run([&] {
    fw::hal::irq_enable();
    std::size_t sent = 0;
    while (sent < data.size() && wakeups++ < 100000) {
      sent += fw::uart16550_write(&u, data.data() + sent, data.size() - sent);
      fw::hal::wait_for_interrupt();
    }
    while ((fw::uart16550_tx_pending(&u) != 0 || uart.shift_register_busy() || uart.tx_fifo_level() != 0) &&
           wakeups++ < 100000) {
      fw::hal::wait_for_interrupt();
    }
  });
  bus.advance_to(bus.now() + 20000);
  uart.stop_trace();
  if (uart.transmitted_bytes() != data) {
    std::cerr << "uart_line_vcd: the line monitor saw " << uart.transmitted_bytes().size()
              << " bytes, not the " << data.size() << " sent\n";
    return 1;
  }
  std::ofstream out(argv[2], std::ios::binary);
  out.write(reinterpret_cast<const char*>(data.data()), static_cast<std::streamsize>(data.size()));
  out.close();
  if (!out) {
    std::cerr << "uart_line_vcd: cannot write " << argv[2] << "\n";
    return 1;
  }
  std::cout << "uart_line_vcd: " << data.size() << " bytes through the RTL, VCD " << argv[1] << "\n";
  return 0;
}
