# Tests of the sim/ component (label: sim).
include(track_tests.cmake OPTIONAL)
include(vehicle_tests.cmake OPTIONAL)
include(scr_tests.cmake OPTIONAL)
include(reward_tests.cmake OPTIONAL)
include(traffic_tests.cmake OPTIONAL)
include(sensors_tests.cmake OPTIONAL)
include(env_tests.cmake OPTIONAL)
