// Bad: std::string (rule: stl-header; it also allocates and throws).
#include <string>

unsigned name_length(const char* name) {
  std::string s(name);
  return static_cast<unsigned>(s.size());
}
