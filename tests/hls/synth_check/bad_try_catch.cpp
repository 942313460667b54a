// Bad: a try/catch block (rule: exceptions). Rejected by g++ -fno-exceptions.
int guarded_add(int a, int b) {
  int r = 0;
  try {
    r = a + b;
  } catch (...) {
    r = 0;
  }
  return r;
}
