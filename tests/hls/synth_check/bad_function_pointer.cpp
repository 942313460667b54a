// Bad: a call through a function pointer (rule: indirect-call).
typedef int (*op_t)(int);

int twice(int x) { return 2 * x; }
int negate(int x) { return -x; }

int apply(int which, int x) {
  op_t op = which ? twice : negate;
  return op(x);
}
