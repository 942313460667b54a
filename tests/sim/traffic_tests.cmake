# Unit tests of the traffic and reference-driver models (sim/traffic.cmake, docs/sim-traffic.md).
cpsdrive_add_catch_test(sim_traffic_tests LABEL sim
  SOURCES test_idm.cpp test_mobil.cpp test_lateral_control.cpp test_leader_profile.cpp
  LIBS cpsdrive_sim_traffic)
