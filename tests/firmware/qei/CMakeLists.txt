# tests/firmware/qei: (being written)
