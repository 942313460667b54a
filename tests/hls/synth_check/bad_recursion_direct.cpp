// Bad: a function that calls itself (rule: recursion). Call depth must be bounded at
// synthesis time; a run-time argument bounds nothing.
int factorial(int n) { return n <= 1 ? 1 : n * factorial(n - 1); }
