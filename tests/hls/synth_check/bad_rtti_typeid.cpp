// Bad: typeid (rule: rtti). Rejected by g++ -fno-rtti. (<typeinfo> is deliberately not
// included: it is a forbidden header of its own, and this example shows one rule.)
struct Sample {
  int v;
};

bool same_type(const Sample& a, const Sample& b) { return typeid(a) == typeid(b); }
