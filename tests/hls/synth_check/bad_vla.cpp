// Bad: a variable-length array (GNU extension) makes the stack frame's size known only
// at run time (rule: dynamic-stack).
int window_sum(int n) {
  int buf[n];
  int s = 0;
  for (int i = 0; i < n; ++i) {
    buf[i] = i;
    s += buf[i];
  }
  return s;
}
