# Unit tests of cpsdrive's native bit-accurate fixed-point type (hls/include/cpsdrive/hls/native_fixed.hpp).
cpsdrive_add_catch_test(hls_fixed_tests LABEL hls SOURCES test_native_fixed.cpp LIBS cpsdrive_hls)
