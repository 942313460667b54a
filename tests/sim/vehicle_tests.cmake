# Unit tests of the vehicle dynamics (sim/include/cpsdrive/sim/vehicle.hpp).
cpsdrive_add_catch_test(sim_vehicle_tests LABEL sim
  SOURCES test_vehicle.cpp
  LIBS cpsdrive_sim_vehicle)
