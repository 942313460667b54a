# firmware/drivers/imu: (being written)
