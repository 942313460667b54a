# firmware/drivers/accel: (being written)
