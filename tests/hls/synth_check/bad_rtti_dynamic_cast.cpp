// Bad: dynamic_cast (rule: rtti). Rejected by g++ -fno-rtti. dynamic_cast needs a
// polymorphic class, so the vtables of Layer/Dense also fire the virtual rule.
struct Layer {
  virtual ~Layer() {}
  virtual int width() const { return 0; }
};
struct Dense : Layer {
  int width() const override { return 8; }
};

int dense_width(Layer* l) {
  Dense* d = dynamic_cast<Dense*>(l);
  return d ? d->width() : -1;
}

int make_and_ask() {
  Dense d;
  return dense_width(&d);
}
