# tests/firmware/intc: (being written)
