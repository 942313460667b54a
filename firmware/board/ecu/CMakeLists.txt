# firmware/board/ecu: (being written)
