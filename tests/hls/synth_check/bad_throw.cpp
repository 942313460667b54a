// Bad: throws an exception (rule: exceptions). Rejected by g++ -fno-exceptions.
int checked_div(int a, int b) {
  if (b == 0) {
    throw b;
  }
  return a / b;
}
