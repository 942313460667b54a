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

# The budget is a verdict: a block over it fails, and says which figure.
cpsdrive_add_expected_failure(synth_budget_is_enforced LABEL rtl
  REGEX "gpio over its cell budget: luts [0-9]+ > budget 100; flip_flops [0-9]+ > budget 100"
  COMMAND ${rtl_python} ${PROJECT_SOURCE_DIR}/rtl/synth/rtl_synth.py --block gpio --top gpio_axil
          --budget ${CMAKE_CURRENT_SOURCE_DIR}/tight_budget.json --out ${CMAKE_CURRENT_BINARY_DIR}/synth_tight.json
          ${CPSDRIVE_RTL_gpio_SOURCES})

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

# ---------------------------------------------------------------- sigrok-cli decodes the RTL's serial line
add_executable(uart_line_vcd uart_line_vcd.cpp)
target_link_libraries(uart_line_vcd PRIVATE cpsdrive_fw_uart16550 cpsdrive_board_cosim)
cpsdrive_warnings(uart_line_vcd)
cpsdrive_add_program_test(sigrok_decodes_uart_rtl LABEL rtl
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sigrok_uart_check.sh $<TARGET_FILE:uart_line_vcd>
          ${CMAKE_CURRENT_SOURCE_DIR}/sigrok_uart_check.py ${CMAKE_CURRENT_BINARY_DIR}/sigrok)

# ---------------------------------------------------------------- the same tests catch a deliberate RTL bug
# The UART driver's tests on the mutant UART (its TX FIFO full at 15 entries: rtl/CMakeLists.txt) must
# fail, and fail where the bug shows: the driver's 16-byte refills lose a byte to the full FIFO, so the
# line carries other bytes than the firmware wrote.
add_executable(test_uart16550_driver_rtl_mutant ${fw_tests}/uart16550/test_uart16550_driver.cpp)
target_link_libraries(test_uart16550_driver_rtl_mutant PRIVATE Catch2::Catch2WithMain cpsdrive_fw_uart16550
                                                               cpsdrive_board_cosim_uart_mutant)
target_compile_definitions(test_uart16550_driver_rtl_mutant PRIVATE CPSDRIVE_DRIVER_TEST_RTL=1)
target_compile_options(test_uart16550_driver_rtl_mutant PRIVATE -O0)
cpsdrive_warnings(test_uart16550_driver_rtl_mutant)
cpsdrive_add_expected_failure(uart_driver_tests_catch_fifo_off_by_one LABEL rtl
  REGEX "CHECK\\( b.model.transmitted_bytes\\(\\) == data \\).*test cases:.*failed"
  COMMAND $<TARGET_FILE:test_uart16550_driver_rtl_mutant>)

# ---------------------------------------------------------------- the co-simulation's speed (a bench, not a test)
add_executable(rtl_cosim_speed rtl_cosim_speed.cpp)
target_link_libraries(rtl_cosim_speed PRIVATE cpsdrive_host_ecu)
cpsdrive_warnings(rtl_cosim_speed)

# ---------------------------------------------------------------- the blocks' own self-checking test benches
# Each drives its Verilated AXI top cycle by cycle beside a C++ reference of the block's model and checks
# every edge and every read (the header of each names what it covers); `--vcd FILE` traces it.
# The models are verilated with --trace (VM_TRACE). The UART's benches run once per register stride,
# and its lockstep bench runs the RTL beside the real C++ model on random traffic.
function(cpsdrive_rtl_bench name source)
  cmake_parse_arguments(ARG "" "" "DEFINES;LIBS" ${ARGN})
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE cpsdrive_rtl_models ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE VM_TRACE=1 ${ARG_DEFINES})
  # A bench's time is in the Verilated model it drives, which has its own flags: -O1 compiles the bench
  # in half the time of the preset's -O3.
  target_compile_options(${name} PRIVATE -O1)
  cpsdrive_warnings(${name})
  cpsdrive_add_program_test(${name} LABEL rtl COMMAND $<TARGET_FILE:${name}>)
endfunction()
cpsdrive_rtl_bench(tb_qei qei/tb_qei.cpp)
cpsdrive_rtl_bench(tb_gpio gpio/tb_gpio.cpp)
foreach(shift_offset 2:0x1000 0:0)
  string(REPLACE ":" ";" so ${shift_offset})
  list(GET so 0 shift)
  list(GET so 1 offset)
  cpsdrive_rtl_bench(tb_uart16550_s${shift} uart16550/tb_uart16550.cpp
                     DEFINES TB_REG_SHIFT=${shift} TB_REG_OFFSET=${offset})
  cpsdrive_rtl_bench(tb_uart16550_model_lockstep_s${shift} uart16550/tb_uart16550_diff.cpp
                     DEFINES TB_REG_SHIFT=${shift} TB_REG_OFFSET=${offset} LIBS cpsdrive_board_uart16550)
endforeach()

# ---------------------------------------------------------------- a short HIL run with the RTL on the board
# cpsdrive hil in process and cpsdrive-ecu --rtl uart,qei over vcan0 in User-Mode Linux (docs/rtl.md).
# It may run beside another test: at --time-scale 0.01 the deadline is 2 s of wall time for 20 ms of
# board time, and the RTL board computes 20 ms in about 0.3 s alone, 0.6 s with half the CPU.
if(NOT CPSDRIVE_SANITIZE)
  cpsdrive_add_uml_test(hil_rtl VCAN 1 TIMEOUT 300
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hil_rtl_in_uml.sh $<TARGET_FILE:cpsdrive> ${CMAKE_CURRENT_SOURCE_DIR}/check_hil_rtl.py)
  set_tests_properties(uml/hil_rtl PROPERTIES LABELS "rtl;uml")
endif()
