// The common part of the probe images: main calls the case's probe() (one per case file) and keeps
// its result alive; fw_trap, which every image must define, does nothing.
#include <stdint.h>

uint32_t probe(uint32_t x);

volatile uint32_t probe_input = 3;
volatile uint32_t probe_output = 0;

extern "C" void fw_trap(uint32_t, uint32_t, uint32_t) {}

int main() {
  probe_output = probe(probe_input);
  return 0;
}
