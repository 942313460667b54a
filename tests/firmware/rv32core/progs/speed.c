/* tests/firmware/rv32core: the speed program of docs/firmware-rv32-core.md (not a test): about
   10^8 instructions of CRC, loads, stores and branches, to measure how many instructions per second
   rv32_core runs (`rv32core_run --stats speed.elf`). */
#include <stdint.h>

#define CONSOLE_THR ((volatile uint8_t*)0x10000000u)
#define CONSOLE_LSR ((volatile uint8_t*)0x10000005u)

static uint8_t buffer[4096];

static void put_char(char c) {
  while ((*CONSOLE_LSR & 0x20u) == 0) {
  }
  *CONSOLE_THR = (uint8_t)c;
}

int main(void) {
  uint32_t x = 1u;
  for (int i = 0; i < 4096; ++i) {
    x = x * 1664525u + 1013904223u;
    buffer[i] = (uint8_t)(x >> 24);
  }
  uint32_t crc = 0xFFFFFFFFu;
  for (int round = 0; round < 420; ++round) {
    for (int i = 0; i < 4096; ++i) {
      crc ^= buffer[i];
      for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    }
    buffer[round] ^= (uint8_t)crc;
  }
  for (int shift = 28; shift >= 0; shift -= 4) put_char("0123456789abcdef"[(crc >> shift) & 15u]);
  put_char('\n');
  return 0;
}
