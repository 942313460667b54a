// Good: the C headers a kernel may include, in C++ mode. <math.h> here is libstdc++'s
// wrapper: it includes <cmath>, which includes <bits/stl_algobase.h>, <limits>, <new>...
// Those are reached through an allowed header, not included by the kernel, so they must
// not be reported. <cstdint>/<cstddef>/<cmath> spellings are allowed too.
#include <float.h>
#include <limits.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmath>
#include <cstddef>
#include <cstdint>

int32_t scaled(float x) {
  float y = floorf(x * 256.0f);
  if (y > static_cast<float>(INT32_MAX)) {
    return INT32_MAX;
  }
  return static_cast<int32_t>(std::fabs(y)) + static_cast<int32_t>(sizeof(size_t) + FLT_DIG);
}

void clear16(uint8_t (&buf)[16]) { memset(buf, 0, sizeof buf); }
