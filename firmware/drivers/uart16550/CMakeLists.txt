# firmware/drivers/uart16550: (being written)
