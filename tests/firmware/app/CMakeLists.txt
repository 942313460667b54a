# tests/firmware/app: (being written)
