// Good: what synthesizable kernel code looks like; the checker must pass it.
//  - fixed-size C arrays only (no std::array / std::vector),
//  - labelled loops with constant trip counts and #pragma HLS directives
//    (g++ ignores them: the checker passes -Wno-unknown-pragmas),
//  - compile-time recursion through templates (sum_tree<N> calls sum_tree<N/2>): each
//    instantiation is a distinct function, so the call graph has no cycle,
//  - a call with more than six arguments (x86-64 passes the rest on the stack, which
//    -fcallgraph-info=su calls "dynamic,bounded": not a variable-size frame),
//  - a non-virtual class template, constexpr helpers, and only C headers plus
//    allocation-free utility headers (<stdint.h>, <stddef.h>, <math.h>, <type_traits>).
#include <math.h>
#include <stddef.h>
#include <stdint.h>

#include <type_traits>

namespace {

constexpr int kInputs = 8;
constexpr int kOutputs = 4;

// Adder tree over a fixed-size array, unrolled by template recursion on the length.
template <int N, int Offset = 0>
struct sum_tree {
  static int32_t run(const int32_t (&x)[kInputs]) {
    return sum_tree<N / 2, Offset>::run(x) + sum_tree<N - N / 2, Offset + N / 2>::run(x);
  }
};
template <int Offset>
struct sum_tree<1, Offset> {
  static int32_t run(const int32_t (&x)[kInputs]) { return x[Offset]; }
};

template <typename T>
constexpr T clamp_to(T v, T lo, T hi) {
  static_assert(std::is_integral_v<T>, "integer datapath");
  return v < lo ? lo : (v > hi ? hi : v);
}

template <int Rows, int Cols>
class Dense {
 public:
  void load(const int16_t (&w)[Rows][Cols]) {
  load_rows:
    for (int r = 0; r < Rows; ++r) {
    load_cols:
      for (int c = 0; c < Cols; ++c) {
#pragma HLS PIPELINE II = 1
        w_[r][c] = w[r][c];
      }
    }
  }

  void forward(const int16_t (&in)[Cols], int32_t (&out)[Rows]) const {
  rows:
    for (int r = 0; r < Rows; ++r) {
#pragma HLS PIPELINE II = 1
      int32_t acc = 0;
    macs:
      for (int c = 0; c < Cols; ++c) {
#pragma HLS UNROLL
        acc += static_cast<int32_t>(w_[r][c]) * in[c];
      }
      out[r] = clamp_to<int32_t>(acc, -32768, 32767);
    }
  }

 private:
  int16_t w_[Rows][Cols];
};

// Eight operands: two of them go on the stack at -O0.
int32_t sum8(int32_t a, int32_t b, int32_t c, int32_t d, int32_t e, int32_t f, int32_t g,
             int32_t h) {
  return a + b + c + d + e + f + g + h;
}

}  // namespace

// Top function: a fixed-size layer followed by an adder tree and a float epilogue.
extern "C" int32_t good_kernel_top(const int16_t weights[kOutputs][kInputs],
                                   const int16_t input[kInputs], float* norm) {
#pragma HLS INTERFACE mode = s_axilite port = return
#pragma HLS ARRAY_PARTITION variable = input complete
  static const int16_t kBias[kOutputs] = {1, -1, 2, -2};
  Dense<kOutputs, kInputs> layer;
  int16_t w[kOutputs][kInputs];
  int16_t in[kInputs];
copy_w:
  for (int r = 0; r < kOutputs; ++r) {
    for (int c = 0; c < kInputs; ++c) {
      w[r][c] = weights[r][c];
    }
  }
copy_in:
  for (int c = 0; c < kInputs; ++c) {
    in[c] = input[c];
  }
  layer.load(w);
  int32_t out[kOutputs];
  layer.forward(in, out);
  int32_t padded[kInputs] = {};
pad:
  for (int r = 0; r < kOutputs; ++r) {
    padded[r] = out[r] + kBias[r];
  }
  const int32_t total = sum_tree<kInputs>::run(padded) +
                        sum8(out[0], out[1], out[2], out[3], in[0], in[1], in[2], in[3]);
  *norm = sqrtf(fabsf(static_cast<float>(total)));
  return total;
}
