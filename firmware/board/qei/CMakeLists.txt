# firmware/board/qei: (being written)
