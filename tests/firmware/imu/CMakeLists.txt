# tests/firmware/imu: (being written)
