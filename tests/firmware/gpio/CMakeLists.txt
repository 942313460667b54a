# tests/firmware/gpio: (being written)
