# firmware/drivers/intc: (being written)
