# tests/firmware/uart16550: (being written)
