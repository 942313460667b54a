// Bad: a function-local static with a run-time initialiser needs the C++ runtime's
// guard (__cxa_guard_acquire/release): rule cxx-runtime.
int read_sensor(int channel);

int calibration(int channel) {
  static const int offset = read_sensor(0);
  return read_sensor(channel) - offset;
}
