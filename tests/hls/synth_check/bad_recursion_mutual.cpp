// Bad: two functions that call each other (rule: recursion, mutual).
bool is_odd(unsigned n);

bool is_even(unsigned n) { return n == 0 ? true : is_odd(n - 1); }

bool is_odd(unsigned n) { return n == 0 ? false : is_even(n - 1); }
