// Bad: heap allocation with new[]/delete[] (rule: heap).
// A hardware memory needs a size fixed at synthesis time; operator new has none.
int scratch_sum(int n) {
  int* buf = new int[n];
  int s = 0;
  for (int i = 0; i < n; ++i) {
    buf[i] = i;
    s += buf[i];
  }
  delete[] buf;
  return s;
}
