// Bad: a virtual call through a pointer to a class whose vtable lives in another
// translation unit (rule: virtual). The object has no vtable symbol at all; only the
// compiler's GIMPLE dump (OBJ_TYPE_REF) shows the virtual dispatch.
struct Policy {
  virtual int act(int state) const;
};

int choose(const Policy& p, int state) { return p.act(state); }
