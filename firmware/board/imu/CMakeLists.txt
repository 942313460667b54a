# firmware/board/imu: (being written)
