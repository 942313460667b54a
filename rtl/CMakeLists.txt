# rtl/: the board's peripherals in Verilog (docs/rtl.md). Each block is one folder with its core, its
# AXI4-Lite top (<block>_axil: rtl/common/axil_regbus.v in front of the core) and, where a lint rule
# is waived, its Verilator configuration file <block>.vlt. This file verilates the tops into
# cpsdrive_rtl_models, the C++ the co-simulation (firmware/board/cosim) and the test benches
# (tests/rtl) link. Lint, synthesis and place-and-route are tests (tests/rtl/CMakeLists.txt).
file(GLOB rtl_common CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/common/*.v)
foreach(block uart16550 qei gpio)
  file(GLOB rtl_${block} CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${block}/*.v)
  file(GLOB rtl_${block}_waivers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${block}/*.vlt)
  set(CPSDRIVE_RTL_${block}_SOURCES ${rtl_common} ${rtl_${block}} CACHE INTERNAL "")
  set(CPSDRIVE_RTL_${block}_WAIVERS ${rtl_${block}_waivers} CACHE INTERNAL "")
endforeach()

add_library(cpsdrive_rtl_models STATIC)
# The board's UART (4-byte stride, registers from 0x1000) and a byte-wide one (QEMU virt's layout).
cpsdrive_verilated_model(cpsdrive_rtl_models PREFIX Vuart16550_axil_s2 TOP uart16550_axil TRACE
                         SOURCES ${CPSDRIVE_RTL_uart16550_SOURCES} WAIVERS ${CPSDRIVE_RTL_uart16550_WAIVERS}
                         PARAMS REG_SHIFT=2 REG_OFFSET=4096)
cpsdrive_verilated_model(cpsdrive_rtl_models PREFIX Vuart16550_axil_s0 TOP uart16550_axil TRACE
                         SOURCES ${CPSDRIVE_RTL_uart16550_SOURCES} WAIVERS ${CPSDRIVE_RTL_uart16550_WAIVERS}
                         PARAMS REG_SHIFT=0 REG_OFFSET=0)
cpsdrive_verilated_model(cpsdrive_rtl_models PREFIX Vqei_axil TOP qei_axil TRACE
                         SOURCES ${CPSDRIVE_RTL_qei_SOURCES} WAIVERS ${CPSDRIVE_RTL_qei_WAIVERS})
cpsdrive_verilated_model(cpsdrive_rtl_models PREFIX Vgpio_axil TOP gpio_axil TRACE
                         SOURCES ${CPSDRIVE_RTL_gpio_SOURCES} WAIVERS ${CPSDRIVE_RTL_gpio_WAIVERS})
# Verilator's headers and the generated ones are third-party code to the project's warnings.
set_target_properties(cpsdrive_rtl_models PROPERTIES SYSTEM TRUE POSITION_INDEPENDENT_CODE OFF)
cpsdrive_verilator_runtime_only_once(cpsdrive_rtl_models)

# The mutant UART (tests/rtl: the drivers' tests must fail on it): the shipped core with its TX FIFO
# "full" one entry early, an off-by-one in the FIFO count check, made here from the real source so the
# mutant always follows it. The mutant's classes have the real ones' names; only the mutant's own test
# program links them. Verilated without tracing: nobody traces it.
if(CPSDRIVE_BUILD_TESTS)
  set(core_v ${CMAKE_CURRENT_SOURCE_DIR}/uart16550/uart16550_core.v)
  file(READ ${core_v} core_text)
  string(REPLACE "tx_level[4]" "(tx_level >= 5'd15)" mutant_text "${core_text}")
  if(mutant_text STREQUAL core_text)
    message(FATAL_ERROR "rtl/CMakeLists.txt: the mutant's pattern 'tx_level[4]' is gone from ${core_v}: update the mutant")
  endif()
  set(mutant_dir ${CMAKE_CURRENT_BINARY_DIR}/mutant)
  file(WRITE ${mutant_dir}/uart16550_core.v.new "${mutant_text}")
  file(COPY_FILE ${mutant_dir}/uart16550_core.v.new ${mutant_dir}/uart16550_core.v ONLY_IF_DIFFERENT)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${core_v})
  set(mutant_sources ${CPSDRIVE_RTL_uart16550_SOURCES})
  list(FILTER mutant_sources EXCLUDE REGEX "uart16550_core\\.v$")
  list(APPEND mutant_sources ${mutant_dir}/uart16550_core.v)
  add_library(cpsdrive_rtl_models_mutant STATIC)
  cpsdrive_verilated_model(cpsdrive_rtl_models_mutant PREFIX Vuart16550_axil_s2 TOP uart16550_axil
                           SOURCES ${mutant_sources} WAIVERS ${CPSDRIVE_RTL_uart16550_WAIVERS}
                           PARAMS REG_SHIFT=2 REG_OFFSET=4096)
  cpsdrive_verilated_model(cpsdrive_rtl_models_mutant PREFIX Vuart16550_axil_s0 TOP uart16550_axil
                           SOURCES ${mutant_sources} WAIVERS ${CPSDRIVE_RTL_uart16550_WAIVERS}
                           PARAMS REG_SHIFT=0 REG_OFFSET=0)
  set_target_properties(cpsdrive_rtl_models_mutant PROPERTIES SYSTEM TRUE)
  cpsdrive_verilator_runtime_only_once(cpsdrive_rtl_models_mutant)
endif()
