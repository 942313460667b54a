# firmware/drivers/timer: (being written)
