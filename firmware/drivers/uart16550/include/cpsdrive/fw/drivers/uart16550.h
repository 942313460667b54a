// cpsdrive::fw the interrupt-driven 16550 UART driver (portable): a transmit ring the ISR drains
// into the TX FIFO on "THR empty", a receive ring the ISR fills from the RX FIFO on "data
// available", "character timeout" and "line status", and error counters. Serves the ECU board's
// AXI UART 16550 (4-byte stride, 32-bit accesses) and QEMU virt's NS16550A (byte stride) through
// hal::reg8_window. The line is 8N1 with FIFOs on (RX trigger 8).
//
// Concurrency: one task context (write/read/tx_pending) and the ISR. The task side changes the
// rings and IER only with interrupts off (hal::irq_save_disable); the ISR runs with interrupts off.
// Bytes received with a parity error, a framing error or as a break are counted and dropped (they
// are not in the receive ring). Nothing here waits, except uart16550_flush_polled (for panics).
// Freestanding: C headers only, static storage (the application owns the uart16550 object).
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "cpsdrive/fw/drivers/uart16550_regs.h"
#include "cpsdrive/fw/hal/mmio.h"

namespace cpsdrive::fw {

inline constexpr size_t uart16550_tx_ring_size = 256;  // powers of two: indices wrap by masking
inline constexpr size_t uart16550_rx_ring_size = 128;

struct uart16550_config {
  hal::reg8_window regs;
  uint32_t ref_hz;  // the UART's reference clock (fw::board::uart_hz on the ECU board)
  uint32_t baud;
};

struct uart16550_stats {
  uint32_t overrun;     // LSR.OE seen (each is one or more characters the RX FIFO had no room for)
  uint32_t parity;      // characters received with LSR.PE (dropped)
  uint32_t framing;     // characters received with LSR.FE (dropped)
  uint32_t breaks;      // break conditions (LSR.BI; their 0x00 character is dropped)
  uint32_t rx_dropped;  // good characters lost because the receive ring was full
  uint32_t tx_dropped;  // bytes uart16550_write refused because the transmit ring was full
  uint32_t interrupts;  // uart16550_isr calls
};

struct uart16550 {
  uart16550_config cfg;
  uint8_t ier;  // what IER holds (the driver is its only writer, so no read-modify-write)
  // Free-running indices (the fill level is head - tail even across the 2^32 wrap). The task
  // side owns tx_head and rx_tail, the ISR owns tx_tail and rx_head.
  uint32_t tx_head, tx_tail;
  uint32_t rx_head, rx_tail;
  uart16550_stats stats;
  uint8_t tx_ring[uart16550_tx_ring_size];
  uint8_t rx_ring[uart16550_rx_ring_size];
};

// 8N1, FIFOs on and reset, RX trigger 8, divisor round(ref_hz / (16 * baud)), DTR, RTS and OUT2 on
// (OUT2 gates the interrupt on PC-style boards; elsewhere it is a spare output). RX and line-status
// interrupts enabled. false (and the registers untouched) when baud is 0 or the divisor would be
// 0 or above 65535. The processor's interrupts are the application's business.
bool uart16550_init(uart16550* u, const uart16550_config* cfg);

// The divisor uart16550_init would program for these clocks: 0 when none fits in 1..65535.
uint32_t uart16550_divisor(uint32_t ref_hz, uint32_t baud);

// Queues what fits in the transmit ring and returns that count (the rest counts as tx_dropped);
// the THR-empty interrupt takes it from there.
size_t uart16550_write(uart16550* u, const uint8_t* data, size_t n);

// Takes up to max received bytes from the receive ring; returns the count (0 when none).
size_t uart16550_read(uart16550* u, uint8_t* out, size_t max);

// Bytes in the transmit ring not yet given to the TX FIFO (0 does not mean the line is idle: up
// to 16 bytes may still be in the FIFO and one in the shift register).
size_t uart16550_tx_pending(const uart16550* u);

// The interrupt handler: services every pending source (line status, received data, character
// timeout, THR empty, modem status) until IIR reports none.
void uart16550_isr(uart16550* u);

void uart16550_get_stats(const uart16550* u, uart16550_stats* out);

// For panics, with interrupts off: moves the transmit ring into the TX FIFO by polling THRE and
// waits for TEMT (the line idle). Gives up after max_polls LSR reads; true when everything left.
bool uart16550_flush_polled(uart16550* u, uint32_t max_polls);

}  // namespace cpsdrive::fw
