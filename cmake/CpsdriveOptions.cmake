# User-facing build switches of cpsdrive, in one place.
option(CPSDRIVE_BUILD_TESTS "Build the Catch2 test suites and register them with CTest" ON)
option(CPSDRIVE_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(CPSDRIVE_SANITIZE "Build project code with AddressSanitizer and UBSan" OFF)
# The libFuzzer build (scripts/fuzz.sh, docs/fuzzing.md): clang only, its own build folder.
option(CPSDRIVE_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; project code instrumented)" OFF)
option(CPSDRIVE_WERROR "Treat warnings in project code as errors" ON)

# The HLS kernel compiles against the project's own bit-accurate fixed-point type by default.
# Users who have Vitis HLS (or Xilinx's open-source HLS_arbitrary_Precision_Types) can point
# this at the folder that holds ap_fixed.h, and the same kernel is built against the real type.
set(CPSDRIVE_AP_FIXED_INCLUDE_DIR "" CACHE PATH
    "Folder holding Xilinx ap_fixed.h; when set, the HLS kernel uses ap_fixed instead of cpsdrive's native type")

# The board's peripherals in Verilog (rtl/), Verilated and co-simulated under the firmware drivers.
# Off in the sanitizer preset (Verilator's generated C++ is third-party code and slow to compile
# instrumented; the wrappers around it are exercised by the default preset's tests) and in the fuzz
# build (nothing there uses it).
option(CPSDRIVE_RTL "Verilate rtl/ and build the RTL co-simulation (needs verilator)" ON)
