# firmware/drivers/sja1000: (being written)
