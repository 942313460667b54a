// Byte-at-a-time C string functions for the rv32 images (declared in libc/include/string.h). Small
// rather than fast: they serve struct copies and short buffers, and code size is the budget.
//
// GCC recognises these very loops as memcpy/memset and would compile them into calls to
// themselves; no-tree-loop-distribute-patterns keeps them loops.
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#define CPSDRIVE_RV32_LIBC __attribute__((optimize("no-tree-loop-distribute-patterns")))

extern "C" {

CPSDRIVE_RV32_LIBC void* memcpy(void* dst, const void* src, size_t n) {
  auto* d = static_cast<uint8_t*>(dst);
  const auto* s = static_cast<const uint8_t*>(src);
  while (n-- != 0) *d++ = *s++;
  return dst;
}

CPSDRIVE_RV32_LIBC void* memmove(void* dst, const void* src, size_t n) {
  auto* d = static_cast<uint8_t*>(dst);
  const auto* s = static_cast<const uint8_t*>(src);
  if (d < s) {
    while (n-- != 0) *d++ = *s++;
  } else {
    while (n-- != 0) d[n] = s[n];
  }
  return dst;
}

CPSDRIVE_RV32_LIBC void* memset(void* dst, int c, size_t n) {
  auto* d = static_cast<uint8_t*>(dst);
  while (n-- != 0) *d++ = static_cast<uint8_t>(c);
  return dst;
}

CPSDRIVE_RV32_LIBC int memcmp(const void* a, const void* b, size_t n) {
  const auto* x = static_cast<const uint8_t*>(a);
  const auto* y = static_cast<const uint8_t*>(b);
  for (; n != 0; --n, ++x, ++y) {
    if (*x != *y) return *x < *y ? -1 : 1;
  }
  return 0;
}

CPSDRIVE_RV32_LIBC size_t strlen(const char* s) {
  size_t n = 0;
  while (s[n] != '\0') ++n;
  return n;
}

}  // extern "C"
