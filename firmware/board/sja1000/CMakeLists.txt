# firmware/board/sja1000: (being written)
