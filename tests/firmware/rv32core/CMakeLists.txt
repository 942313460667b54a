# tests/firmware/rv32core: (being written)
