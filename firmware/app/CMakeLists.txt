# firmware/app: (being written)
