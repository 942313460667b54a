// Bad: heap allocation with malloc/free (rule: heap). <stdlib.h> itself is allowed;
// calling its allocator is not.
#include <stdlib.h>

int scratch_sum(int n) {
  int* buf = static_cast<int*>(malloc(sizeof(int) * static_cast<unsigned>(n)));
  int s = 0;
  for (int i = 0; i < n; ++i) {
    buf[i] = i;
    s += buf[i];
  }
  free(buf);
  return s;
}
