# firmware/rv32: (being written)
