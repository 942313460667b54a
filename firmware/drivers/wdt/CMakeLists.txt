# firmware/drivers/wdt: (being written)
