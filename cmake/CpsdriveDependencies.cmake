# Third-party packages, all from Debian (scripts/install-deps.sh installs them).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
if(CPSDRIVE_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
endif()
if(CPSDRIVE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)
