// Double arithmetic on a core without an FPU: g++ calls libgcc's soft-float routines for it.
#include <stdint.h>

uint32_t probe(uint32_t x) {
  const double scaled = static_cast<double>(x) * 0.75 + 1.5;
  return static_cast<uint32_t>(scaled);
}
