// Bad: std::vector (rule: stl-header). Its allocator also brings in operator new/delete
// (heap) and libstdc++'s std::__throw_* helpers (exceptions).
#include <vector>

int sum_first(int n) {
  std::vector<int> v;
  for (int i = 0; i < n; ++i) {
    v.push_back(i);
  }
  int s = 0;
  for (int x : v) {
    s += x;
  }
  return s;
}
