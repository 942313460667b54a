# Tests of rtl/ (label rtl): lint, the blocks' own Verilator test benches, the firmware drivers' tests
# run unchanged on the Verilated RTL (the same sources as the model's, built with
# CPSDRIVE_DRIVER_TEST_RTL), a mutant UART those tests must catch, sigrok-cli decoding the RTL's
# serial line, and synthesis against the cell budget (docs/rtl.md).
find_program(CPSDRIVE_VERILATOR verilator REQUIRED)
find_program(CPSDRIVE_YOSYS yosys REQUIRED)
find_program(CPSDRIVE_NEXTPNR nextpnr-ice40 REQUIRED)
find_program(CPSDRIVE_SIGROK sigrok-cli REQUIRED)
set(rtl_python /usr/bin/python3)  # Debian's, as the project's other checkers

# ---------------------------------------------------------------- lint: -Wall clean with the checked-in waivers
foreach(block_top uart16550:uart16550_axil qei:qei_axil gpio:gpio_axil)
  string(REPLACE ":" ";" bt ${block_top})
  list(GET bt 0 block)
  list(GET bt 1 top)
  cpsdrive_add_program_test(lint_${block} LABEL rtl
    COMMAND ${CPSDRIVE_VERILATOR} --lint-only -Wall -I${PROJECT_SOURCE_DIR}/rtl/common --top-module ${top}
            ${CPSDRIVE_RTL_${block}_WAIVERS} ${CPSDRIVE_RTL_${block}_SOURCES})
endforeach()

# ---------------------------------------------------------------- synthesis: cells within budget, Fmax
foreach(block_top uart16550:uart16550_axil qei:qei_axil gpio:gpio_axil)
  string(REPLACE ":" ";" bt ${block_top})
  list(GET bt 0 block)
  list(GET bt 1 top)
  cpsdrive_add_program_test(synth_${block} LABEL rtl
    COMMAND ${rtl_python} ${PROJECT_SOURCE_DIR}/rtl/synth/rtl_synth.py --block ${block} --top ${top} --nextpnr
            --budget ${PROJECT_SOURCE_DIR}/rtl/synth/cell_budget.json
            --out ${CMAKE_CURRENT_BINARY_DIR}/synth_${block}.json ${CPSDRIVE_RTL_${block}_SOURCES})
endforeach()

# ---------------------------------------------------------------- the drivers' tests on the RTL
set(fw_tests ${PROJECT_SOURCE_DIR}/tests/firmware)
cpsdrive_add_catch_test(test_uart16550_driver_rtl LABEL rtl SOURCES ${fw_tests}/uart16550/test_uart16550_driver.cpp
                        LIBS cpsdrive_fw_uart16550 cpsdrive_board_cosim)
cpsdrive_add_catch_test(test_qei_driver_rtl LABEL rtl SOURCES ${fw_tests}/qei/test_qei_driver.cpp
                        LIBS cpsdrive_fw_qei cpsdrive_board_cosim)
cpsdrive_add_catch_test(test_gpio_driver_rtl LABEL rtl SOURCES ${fw_tests}/gpio/test_gpio_driver.cpp
                        LIBS cpsdrive_fw_gpio cpsdrive_fw_intc cpsdrive_board_cosim cpsdrive_board_intc)
foreach(t test_uart16550_driver_rtl test_qei_driver_rtl test_gpio_driver_rtl)
  target_compile_definitions(${t} PRIVATE CPSDRIVE_DRIVER_TEST_RTL=1)
endforeach()
