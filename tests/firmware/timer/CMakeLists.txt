# tests/firmware/timer: (being written)
