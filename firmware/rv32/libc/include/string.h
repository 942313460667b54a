// The C string functions of the rv32 images. The bare-metal compiler ships the freestanding headers
// (stdint.h, stddef.h, stdbool.h) but no C library, while portable firmware may use <string.h> and
// g++ itself emits memcpy/memset calls for struct copies and zeroing. Implemented in
// firmware/rv32/libc/string.cpp, compiled into every image (--gc-sections drops the unused ones).
// The hosted build uses the host's own <string.h> instead: this folder is on the rv32 path only.
#pragma once

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

void* memcpy(void* dst, const void* src, size_t n);
void* memmove(void* dst, const void* src, size_t n);
void* memset(void* dst, int c, size_t n);
int memcmp(const void* a, const void* b, size_t n);
size_t strlen(const char* s);

#ifdef __cplusplus
}
#endif
