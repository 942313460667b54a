# firmware/board/wdt: (being written)
