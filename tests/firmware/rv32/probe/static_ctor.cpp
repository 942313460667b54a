// A static object whose constructor runs at start-up (it reads a volatile, so g++ cannot constant-
// initialise it): an .init_array entry, which start.S would never call.
#include <stdint.h>

extern volatile uint32_t probe_input;

namespace {
struct counter {
  uint32_t start;
  counter() : start(probe_input) {}
};
counter c;
}  // namespace

uint32_t probe(uint32_t x) {
  return c.start + x;
}
