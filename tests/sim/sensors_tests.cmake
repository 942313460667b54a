# Unit tests of the sensors (sim/include/cpsdrive/sim/sensors.hpp).
cpsdrive_add_catch_test(sim_sensors_tests LABEL sim
  SOURCES test_sensors.cpp
  LIBS cpsdrive_sim_sensors)
