# Tests of base/ (label base): the shared seeded stream and normal draw, angle wrapping, argument
# checks and atomic output files.
cpsdrive_add_catch_test(base_tests LABEL base
  SOURCES test_splitmix64.cpp test_angle.cpp test_require.cpp test_atomic_file.cpp
  LIBS cpsdrive_base)
