# firmware/board/timer: (being written)
