# tests/firmware/wdt: (being written)
