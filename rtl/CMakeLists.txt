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
