# firmware/board/gpio: (being written)
