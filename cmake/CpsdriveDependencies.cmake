# Third-party packages, all from Debian (scripts/install-deps.sh installs them).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
if(CPSDRIVE_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
  include(Catch)  # catch_discover_tests()
endif()
if(CPSDRIVE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)
# PNG frames of the simulator's top-down renderer (sim/CMakeLists.txt, part render).
find_package(PNG REQUIRED)
# Boost.Asio (header-only, Debian libboost-dev) and threads: the host side and its test programs.
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)
# The CLI's option parsing (CLI11, header-only, Debian libcli11-dev) and its --json output
# (nlohmann-json, header-only, Debian nlohmann-json3-dev): `cpsdrive` and the hls/ tools.
find_package(CLI11 2.1 REQUIRED CONFIG)
find_package(nlohmann_json 3.10 REQUIRED CONFIG)
