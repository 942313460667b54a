# Tests of the hls/ component (label: hls).
include(fixed_tests.cmake OPTIONAL)
include(synth_check_tests.cmake OPTIONAL)
include(kernel_tests.cmake OPTIONAL)
