# Tests of the sim/ component (label: sim).
include(track_tests.cmake OPTIONAL)
include(vehicle_tests.cmake OPTIONAL)
