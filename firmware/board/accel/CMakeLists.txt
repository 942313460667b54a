# firmware/board/accel: (being written)
