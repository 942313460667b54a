# firmware/drivers/gpio: (being written)
