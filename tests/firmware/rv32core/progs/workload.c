/* tests/firmware/rv32core: the differential workload, run on QEMU (-icount shift=0) and on
   rv32_core; both must print exactly the same bytes. Loops, mul/div (including the corner cases
   the specification defines, through inline assembly so the compiler cannot fold them), byte and
   halfword loads and stores, compressed code (-march=rv32imc), a CRC, a sort and a matrix product.
   The minstret and mcycle deltas of the computation are printed too (the printing itself polls the
   UART, which QEMU may keep busy for a while, so it is outside the measured stretch). A calibration
   loop of exactly 2002 instructions shows that QEMU's minstret counts instructions. */
#include <stdint.h>

#define CONSOLE_THR ((volatile uint8_t*)0x10000000u)
#define CONSOLE_LSR ((volatile uint8_t*)0x10000005u)
#define LSR_THRE 0x20u

static void put_char(char c) {
  while ((*CONSOLE_LSR & LSR_THRE) == 0) {
  }
  *CONSOLE_THR = (uint8_t)c;
}

static void put_str(const char* s) {
  while (*s) put_char(*s++);
}

static void put_hex(uint32_t v) {
  for (int shift = 28; shift >= 0; shift -= 4) put_char("0123456789abcdef"[(v >> shift) & 15u]);
}

static void put_dec(uint32_t v) {
  char buf[11];
  int n = 0;
  do {
    buf[n++] = (char)('0' + v % 10u);
    v /= 10u;
  } while (v != 0);
  while (n > 0) put_char(buf[--n]);
}

static void put_line(const char* label, uint32_t v) {
  put_str(label);
  put_hex(v);
  put_char('\n');
}

static uint32_t read_minstret(void) {
  uint32_t v;
  __asm__ volatile("csrr %0, minstret" : "=r"(v));
  return v;
}

static uint32_t read_mcycle(void) {
  uint32_t v;
  __asm__ volatile("csrr %0, mcycle" : "=r"(v));
  return v;
}

static uint32_t lcg_state = 12345u;
static uint32_t lcg(void) {
  lcg_state = lcg_state * 1103515245u + 12345u;
  return lcg_state;
}

/* ---- CRC-32 (IEEE, reflected), bit by bit */
static uint32_t crc32(const uint8_t* p, uint32_t n) {
  uint32_t crc = 0xFFFFFFFFu;
  for (uint32_t i = 0; i < n; ++i) {
    crc ^= p[i];
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

/* ---- shell sort of signed words */
#define SORT_N 300
static int32_t sort_data[SORT_N];
static void shell_sort(int32_t* a, int n) {
  for (int gap = n / 2; gap > 0; gap /= 2) {
    for (int i = gap; i < n; ++i) {
      const int32_t v = a[i];
      int j = i;
      while (j >= gap && a[j - gap] > v) {
        a[j] = a[j - gap];
        j -= gap;
      }
      a[j] = v;
    }
  }
}

/* ---- integer matrix product */
#define MAT_N 10
static int32_t mat_a[MAT_N][MAT_N], mat_b[MAT_N][MAT_N], mat_c[MAT_N][MAT_N];

/* ---- the M extension through its own instructions */
#define OP(name, insn)                                               \
  static uint32_t name(uint32_t a, uint32_t b) {                     \
    uint32_t r;                                                      \
    __asm__ volatile(insn " %0, %1, %2" : "=r"(r) : "r"(a), "r"(b)); \
    return r;                                                        \
  }
OP(op_mul, "mul")
OP(op_mulh, "mulh")
OP(op_mulhsu, "mulhsu")
OP(op_mulhu, "mulhu")
OP(op_div, "div")
OP(op_divu, "divu")
OP(op_rem, "rem")
OP(op_remu, "remu")

static const uint32_t operands[] = {0u,          1u,          0xFFFFFFFFu, 2u,          0xFFFFFFFEu,
                                    7u,          0xFFFFFFF9u, 0x80000000u, 0x7FFFFFFFu, 0x12345678u,
                                    0x9ABCDEF0u, 0x0000FFFFu, 0x00010000u};
#define N_OPERANDS (sizeof operands / sizeof operands[0])

static uint32_t rotl(uint32_t v, unsigned k) {
  return (v << k) | (v >> (32u - k));
}

/* ---- byte and halfword traffic */
static uint8_t bytes[512];
static int16_t halves[256];
static int8_t signed_bytes[256];

struct results {
  uint32_t crc_check, crc_buf, sort_sum, sort_min, sort_max, sorted, trace, mat_sum, muldiv, bytes;
};

static void workload(struct results* r) {
  static const uint8_t check[] = "123456789";
  r->crc_check = crc32(check, 9);
  for (int i = 0; i < 512; ++i) bytes[i] = (uint8_t)(lcg() >> 24);
  r->crc_buf = crc32(bytes, 512);

  for (int i = 0; i < SORT_N; ++i) sort_data[i] = (int32_t)lcg();
  shell_sort(sort_data, SORT_N);
  uint32_t sum = 0, sorted = 1;
  for (int i = 0; i < SORT_N; ++i) {
    sum += (uint32_t)sort_data[i] * (uint32_t)(i + 1);
    if (i > 0 && sort_data[i - 1] > sort_data[i]) sorted = 0;
  }
  r->sort_sum = sum;
  r->sort_min = (uint32_t)sort_data[0];
  r->sort_max = (uint32_t)sort_data[SORT_N - 1];
  r->sorted = sorted;

  for (int i = 0; i < MAT_N; ++i) {
    for (int j = 0; j < MAT_N; ++j) {
      mat_a[i][j] = (int32_t)(lcg() % 2001u) - 1000;
      mat_b[i][j] = (int32_t)(lcg() % 2001u) - 1000;
    }
  }
  for (int i = 0; i < MAT_N; ++i) {
    for (int j = 0; j < MAT_N; ++j) {
      int32_t acc = 0;
      for (int k = 0; k < MAT_N; ++k) acc += mat_a[i][k] * mat_b[k][j];
      mat_c[i][j] = acc;
    }
  }
  uint32_t trace = 0, msum = 0;
  for (int i = 0; i < MAT_N; ++i) {
    trace += (uint32_t)mat_c[i][i];
    for (int j = 0; j < MAT_N; ++j) msum = rotl(msum, 3) ^ (uint32_t)mat_c[i][j];
  }
  r->trace = trace;
  r->mat_sum = msum;

  uint32_t h = 0;
  for (unsigned i = 0; i < N_OPERANDS; ++i) {
    for (unsigned j = 0; j < N_OPERANDS; ++j) {
      const uint32_t a = operands[i], b = operands[j];
      h = rotl(h, 5) ^ op_mul(a, b);
      h = rotl(h, 5) ^ op_mulh(a, b);
      h = rotl(h, 5) ^ op_mulhsu(a, b);
      h = rotl(h, 5) ^ op_mulhu(a, b);
      h = rotl(h, 5) ^ op_div(a, b);
      h = rotl(h, 5) ^ op_divu(a, b);
      h = rotl(h, 5) ^ op_rem(a, b);
      h = rotl(h, 5) ^ op_remu(a, b);
    }
  }
  r->muldiv = h;

  for (int i = 0; i < 256; ++i) {
    halves[i] = (int16_t)(lcg() >> 16);
    signed_bytes[i] = (int8_t)(lcg() >> 24);
  }
  for (int i = 0, j = 511; i < j; ++i, --j) { /* reverse in place */
    const uint8_t t = bytes[i];
    bytes[i] = bytes[j];
    bytes[j] = t;
  }
  int32_t s = 0;
  for (int i = 0; i < 256; ++i) s += halves[i] * signed_bytes[i] + (int32_t)bytes[i];
  r->bytes = (uint32_t)s ^ crc32(bytes, 512);
}

static uint32_t calibration(void) {
  uint32_t before, after;
  __asm__ volatile(
      ".option push\n"
      ".option norvc\n"
      "csrr %0, minstret\n"
      "li t0, 1000\n"
      "1: addi t0, t0, -1\n"
      "bnez t0, 1b\n"
      "csrr %1, minstret\n"
      ".option pop\n"
      : "=&r"(before), "=&r"(after)
      :
      : "t0");
  return after - before;
}

int main(void) {
  struct results r;
  const uint32_t i0 = read_minstret();
  const uint32_t c0 = read_mcycle();
  workload(&r);
  const uint32_t c1 = read_mcycle();
  const uint32_t i1 = read_minstret();
  const uint32_t calib = calibration();

  put_str("cpsdrive rv32 differential workload\n");
  put_line("crc32 check ", r.crc_check);
  put_line("crc32 buffer ", r.crc_buf);
  put_line("sort sum ", r.sort_sum);
  put_line("sort min ", r.sort_min);
  put_line("sort max ", r.sort_max);
  put_line("sorted ", r.sorted);
  put_line("matrix trace ", r.trace);
  put_line("matrix hash ", r.mat_sum);
  put_line("muldiv hash ", r.muldiv);
  put_line("bytes hash ", r.bytes);
  put_str("calib ");
  put_dec(calib);
  put_str("\nminstret ");
  put_dec(i1 - i0);
  put_str("\nmcycle ");
  put_dec(c1 - c0);
  put_char('\n');
  return r.crc_check == 0xCBF43926u && r.sorted == 1u ? 0 : 1;
}
