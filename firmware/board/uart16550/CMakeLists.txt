# firmware/board/uart16550: (being written)
