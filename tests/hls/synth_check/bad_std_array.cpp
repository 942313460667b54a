// Bad: std::array (rule: stl-header). std::array is a fixed-size aggregate that does not
// allocate, so only the header rule fires; the project rule "no STL containers" still
// rejects it: kernel code uses plain C arrays.
#include <array>

int sum4() {
  std::array<int, 4> a{1, 2, 3, 4};
  int s = 0;
  for (int x : a) {
    s += x;
  }
  return s;
}
