// Bad: std::map (rule: stl-header). It also allocates (heap), throws (exceptions), and
// its red-black tree's _M_erase is recursive (recursion).
#include <map>

int lookup(int key) {
  std::map<int, int> table;
  table[key] = key * 2;
  return table[key];
}
