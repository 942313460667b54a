// 3 KiB of .bss: with a 2 KiB stack over a 4 KiB RAM budget, well inside the default 16 KiB.
#include <stdint.h>

namespace {
uint32_t big[768];
}

uint32_t probe(uint32_t x) {
  for (uint32_t i = 0; i < 768; ++i) big[i] = i ^ x;
  return big[x % 768u];
}
