// The QEMU check of the 16550 driver: the unchanged portable driver (firmware/drivers/uart16550),
// built for rv32imc, drives QEMU virt's NS16550A interrupt-driven through the PLIC. Run by
//   qemu-system-riscv32 -M virt -bios none -kernel qemu_uart_selftest.elf -nographic -serial stdio -monitor
//   none
// it prints a banner and a text longer than the driver's transmit ring (so the ring is refilled
// from THR-empty interrupts while it drains), a prompt, reads one line from the UART, echoes it
// upper-cased, prints the driver's counters and ends QEMU: status 0 when every check held, else a
// fail_* code. Its output is deterministic, byte for byte (tests/firmware/rv32/qemu_uart_check.py
// compares it with qemu_uart_expected.txt): counts that depend on how the host delivers the input
// (interrupts per line) are checked here and printed as the check's outcome.
#include <stddef.h>
#include <stdint.h>

#include "cpsdrive/fw/drivers/uart16550.h"
#include "cpsdrive/fw/hal/cpu.h"
#include "cpsdrive/fw/hal/mmio.h"
#include "qemu_virt.h"

namespace {

using namespace cpsdrive::fw;

// QEMU exit codes of a failed run (0 is success).
enum fail_code : uint16_t {
  fail_init = 1,           // uart16550_init refused the configuration
  fail_line_too_long = 2,  // no end of line within line_max bytes
  fail_counters = 3,       // an error or drop counter is not 0
  fail_interrupts = 4,     // the driver's ISR did not run for each PLIC claim of the UART
  fail_foreign_irq = 5,    // the PLIC delivered a source other than the UART
  fail_startup = 6,        // start.S did not copy .data from its load image in ROM
  fail_trap = 0x100,       // an exception: fail_trap | mcause
};

// QEMU ignores the divisor's rate, but the driver wants a valid one: 3.6864 MHz / (16 * 115200) = 2.
constexpr uint32_t ref_hz = 3686400u;
constexpr uint32_t baud = 115200u;
constexpr size_t line_max = 64;

uart16550 uart;
// Initialised data: QEMU loads its image at the load address in ROM, not in RAM, so this reads the
// pattern only if start.S copied .data (it would read 0 otherwise).
volatile uint32_t data_pattern = 0x5A17C0DEu;
// Written by fw_trap, read by main: volatile so main's loops see the updates.
volatile uint32_t uart_claims = 0;
volatile uint32_t foreign_claims = 0;

// Waits (wfi) until done() holds. The check runs with interrupts off and wfi wakes on a pending
// interrupt even so: an interrupt arriving between the check and the wfi cannot be slept through.
template <typename Done>
void wait_until(Done done) {
  for (;;) {
    const uint32_t s = hal::irq_save_disable();
    if (done()) {
      hal::irq_restore(s);
      return;
    }
    hal::wait_for_interrupt();
    hal::irq_restore(s);  // the pending interrupt is taken here
  }
}

// Queues all n bytes: never more than the ring has room for (so nothing counts as tx_dropped),
// sleeping while the ring is full until the ISR has moved bytes into the TX FIFO.
void put(const uint8_t* data, size_t n) {
  while (n > 0) {
    size_t room = 0;
    wait_until([&] {
      room = uart16550_tx_ring_size - uart16550_tx_pending(&uart);
      return room > 0;
    });
    const size_t chunk = n < room ? n : room;
    const size_t queued = uart16550_write(&uart, data, chunk);
    data += queued;
    n -= queued;
  }
}

void put(const char* text) {
  size_t n = 0;
  while (text[n] != '\0') ++n;
  put(reinterpret_cast<const uint8_t*>(text), n);
}

void put_u32(uint32_t v) {
  char digits[10];
  size_t n = 0;
  do {
    digits[n++] = static_cast<char>('0' + v % 10u);
    v /= 10u;
  } while (v != 0);
  uint8_t out[10];
  for (size_t i = 0; i < n; ++i) out[i] = static_cast<uint8_t>(digits[n - 1 - i]);
  put(out, n);
}

// The known text: 16 numbered lines of 64 bytes, 1024 bytes, four times the transmit ring.
constexpr size_t text_lines = 16;
constexpr char line_word[] = "line ";
constexpr char pangram[] = ": the quick brown fox jumps over the lazy dog 0123456789\n";
constexpr size_t text_line_bytes = sizeof(line_word) - 1 + 2 + sizeof(pangram) - 1;
static_assert(text_lines * text_line_bytes > uart16550_tx_ring_size,
              "the known text must not fit in the transmit ring");
uint8_t text[text_lines * text_line_bytes];

size_t make_text() {
  size_t n = 0;
  for (size_t line = 1; line <= text_lines; ++line) {
    for (size_t i = 0; i + 1 < sizeof(line_word); ++i) text[n++] = static_cast<uint8_t>(line_word[i]);
    text[n++] = static_cast<uint8_t>('0' + line / 10u);
    text[n++] = static_cast<uint8_t>('0' + line % 10u);
    for (size_t i = 0; i + 1 < sizeof(pangram); ++i) text[n++] = static_cast<uint8_t>(pangram[i]);
  }
  return n;
}

// Reads up to the end of the line ('\n' or '\r', not stored); false if none within line_max.
bool read_line(uint8_t* line, size_t* len) {
  size_t n = 0;
  for (;;) {
    uint8_t c = 0;
    wait_until([&] { return uart16550_read(&uart, &c, 1) == 1; });
    if (c == '\n' || c == '\r') {
      *len = n;
      return true;
    }
    if (n == line_max) return false;
    line[n++] = c;
  }
}

// Lets everything queued leave: the ring empties into the FIFO, then LSR.TEMT says the FIFO and
// the shift register are empty too (reading LSR here can no longer take an error from the driver).
void drain() {
  wait_until([] { return uart16550_tx_pending(&uart) == 0; });
  while ((hal::read_reg8(uart.cfg.regs, uart16550_reg_lsr) & uart16550_lsr_temt) == 0) {
  }
}

[[noreturn]] void finish(uint16_t code) {
  drain();
  qemu_virt::exit_qemu(code);
}

}  // namespace

// The trap handler start.S calls. A machine external interrupt: claim every pending PLIC source,
// serve the UART's, complete it. Anything else (an exception) ends the test with its cause.
extern "C" void fw_trap(uint32_t mcause, uint32_t mepc, uint32_t mtval) {
  (void)mepc;
  (void)mtval;
  if (mcause != qemu_virt::mcause_machine_external) {
    qemu_virt::exit_qemu(static_cast<uint16_t>(fail_trap | (mcause & 0xFFu)));
  }
  for (;;) {
    const uint32_t source = hal::read32(qemu_virt::plic_m_claim);
    if (source == 0) break;
    if (source == qemu_virt::uart0_irq) {
      uart16550_isr(&uart);
      uart_claims = uart_claims + 1;
    } else {
      foreign_claims = foreign_claims + 1;
    }
    hal::write32(qemu_virt::plic_m_claim, source);
  }
}

int main() {
  const uart16550_config cfg{{qemu_virt::uart0_base, 0, 1}, ref_hz, baud};
  if (!uart16550_init(&uart, &cfg)) qemu_virt::exit_qemu(fail_init);
  qemu_virt::plic_enable_m(qemu_virt::uart0_irq);
  qemu_virt::enable_machine_external_interrupt();
  hal::irq_enable();

  put("cpsdrive rv32 self-test: uart16550 driver on qemu virt, interrupt-driven\n");
  const bool data_ok = data_pattern == 0x5A17C0DEu;
  put(data_ok ? "startup: .data copied from ROM: ok\n" : "startup: .data not copied: FAILED\n");
  if (!data_ok) finish(fail_startup);
  put(text, make_text());
  put("type a line: ");

  uint8_t line[line_max];
  size_t len = 0;
  if (!read_line(line, &len)) finish(fail_line_too_long);
  for (size_t i = 0; i < len; ++i) {
    if (line[i] >= 'a' && line[i] <= 'z') line[i] = static_cast<uint8_t>(line[i] - 'a' + 'A');
  }
  put("\necho: ");
  put(line, len);
  put("\n");

  // One snapshot of both counts: interrupts keep coming while the lines above are sent.
  uart16550_stats st{};
  const uint32_t s = hal::irq_save_disable();
  uart16550_get_stats(&uart, &st);
  const uint32_t claims = uart_claims;
  hal::irq_restore(s);
  put("stats: overrun=");
  put_u32(st.overrun);
  put(" parity=");
  put_u32(st.parity);
  put(" framing=");
  put_u32(st.framing);
  put(" breaks=");
  put_u32(st.breaks);
  put(" rx_dropped=");
  put_u32(st.rx_dropped);
  put(" tx_dropped=");
  put_u32(st.tx_dropped);
  put("\n");
  // Each claim of source 10 called the ISR once; the driver counts its ISR calls.
  const bool irq_ok = st.interrupts > 0 && st.interrupts == claims && foreign_claims == 0;
  put(irq_ok ? "interrupts: every isr call was a PLIC claim of source 10: ok\n"
             : "interrupts: isr calls and PLIC claims disagree: FAILED\n");
  put("done\n");

  if (foreign_claims != 0) finish(fail_foreign_irq);
  if (!irq_ok) finish(fail_interrupts);
  if (st.overrun != 0 || st.parity != 0 || st.framing != 0 || st.breaks != 0 || st.rx_dropped != 0 ||
      st.tx_dropped != 0) {
    finish(fail_counters);
  }
  finish(0);
}
