// Bad: <new> included directly (rule: stl-header), after <cmath> has already pulled
// <new> in. The -H tree does not show the second inclusion (include guard); the
// `-E -dI` pass still sees this directive. <cmath> and its own includes are fine.
#include <cmath>
#include <new>

double half(double x) { return std::ldexp(x, -1); }
