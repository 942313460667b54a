# firmware/drivers/qei: (being written)
