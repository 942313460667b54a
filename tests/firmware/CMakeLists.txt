# Tests of firmware/ (label firmware), one folder per part: the CAN message set, each driver against
# its peripheral model, the board, the control application, the rv32 images.
add_subdirectory(can)
foreach(part board uart16550 sja1000 intc timer wdt gpio qei imu accel rv32core app rv32)
  add_subdirectory(${part})
endforeach()
