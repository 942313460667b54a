# tests/firmware/accel: (being written)
