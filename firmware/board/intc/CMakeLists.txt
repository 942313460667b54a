# firmware/board/intc: (being written)
