# tests/firmware/board: (being written)
