// 2 KiB of constants in ROM: over a 1 KiB text budget, well inside the default 32 KiB.
#include <stdint.h>

namespace {
struct table {
  uint32_t v[512];
};
constexpr table make() {
  table t{};
  for (uint32_t i = 0; i < 512; ++i) t.v[i] = i * 2654435761u;  // no two entries alike: nothing folds
  return t;
}
constexpr table big = make();
}  // namespace

uint32_t probe(uint32_t x) {
  return big.v[x % 512u];
}
