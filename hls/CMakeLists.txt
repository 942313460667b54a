# hls/: the DDQN accelerator kernel (synthesizable C++), its float golden model, the
# C-simulation test bench, the synthesizability checker and the benchmarks.

# The kernel itself: header-only templates plus the top function's translation unit.
add_library(cpsdrive_hls INTERFACE)
target_include_directories(cpsdrive_hls INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
if(CPSDRIVE_AP_FIXED_INCLUDE_DIR)
  if(NOT EXISTS "${CPSDRIVE_AP_FIXED_INCLUDE_DIR}/ap_fixed.h")
    message(FATAL_ERROR "CPSDRIVE_AP_FIXED_INCLUDE_DIR=${CPSDRIVE_AP_FIXED_INCLUDE_DIR} has no ap_fixed.h")
  endif()
  message(STATUS "cpsdrive: HLS kernel built against ap_fixed.h from ${CPSDRIVE_AP_FIXED_INCLUDE_DIR}")
  target_compile_definitions(cpsdrive_hls INTERFACE CPSDRIVE_USE_AP_FIXED=1)
  target_include_directories(cpsdrive_hls SYSTEM INTERFACE ${CPSDRIVE_AP_FIXED_INCLUDE_DIR})
endif()

# The accelerator's top function (what Vitis HLS synthesizes), as a library for C-simulation.
add_library(cpsdrive_hls_top STATIC src/ddqn_top.cpp)
target_link_libraries(cpsdrive_hls_top PUBLIC cpsdrive_hls)
target_compile_options(cpsdrive_hls_top PRIVATE -fno-exceptions -fno-rtti)
cpsdrive_warnings(cpsdrive_hls_top)

# The float golden model (Eigen): host-side reference, never synthesized.
add_library(cpsdrive_golden INTERFACE)
target_include_directories(cpsdrive_golden INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/golden/include)
target_link_libraries(cpsdrive_golden INTERFACE cpsdrive_hls cpsdrive_base Eigen3::Eigen)

# Tools beside the kernel, never synthesized and not part of its public headers: the analytic FPGA
# estimate (tools/include/cpsdrive/hls_tools/fpga_estimate.hpp).
add_library(cpsdrive_hls_tools INTERFACE)
target_include_directories(cpsdrive_hls_tools INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/tools/include)
target_link_libraries(cpsdrive_hls_tools INTERFACE cpsdrive_hls)

# The Vitis-style C-simulation test bench: a plain main that returns 0 only on pass.
add_executable(cpsdrive-hls-csim tb/ddqn_csim_tb.cpp)
target_link_libraries(cpsdrive-hls-csim PRIVATE cpsdrive_hls_top cpsdrive_golden cpsdrive_hls_tools CLI11::CLI11
  nlohmann_json::nlohmann_json)
cpsdrive_warnings(cpsdrive-hls-csim)

# The analytic FPGA estimate of the default network, as a table.
add_executable(cpsdrive-hls-estimate tools/fpga_estimate_main.cpp)
target_link_libraries(cpsdrive-hls-estimate PRIVATE cpsdrive_hls_tools cpsdrive_base CLI11::CLI11 nlohmann_json::nlohmann_json)
cpsdrive_warnings(cpsdrive-hls-estimate)

# Google Benchmark program of hls/: fixed-point kernel against the float model (docs/hls-kernel.md).
if(CPSDRIVE_BUILD_BENCHMARKS)
  add_executable(cpsdrive-hls-bench bench/bench_qnet.cpp)
  target_link_libraries(cpsdrive-hls-bench PRIVATE cpsdrive_golden benchmark::benchmark)
  cpsdrive_warnings(cpsdrive-hls-bench)
endif()
