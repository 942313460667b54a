# tests/firmware/sja1000: (being written)
