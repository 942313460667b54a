// Bad: a virtual function called through a base pointer (rule: virtual): the object
// holds the vtables and the GIMPLE dump shows the virtual dispatch.
struct Activation {
  virtual ~Activation() {}
  virtual int apply(int x) const { return x; }
};
struct Relu : Activation {
  int apply(int x) const override { return x > 0 ? x : 0; }
};

int activate(const Activation* act, int x) { return act->apply(x); }

int relu_of(int x) {
  Relu r;
  return activate(&r, x);
}
