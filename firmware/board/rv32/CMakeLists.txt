# firmware/board/rv32: (being written)
