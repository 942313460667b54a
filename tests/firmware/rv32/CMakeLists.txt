# tests/firmware/rv32: the rv32 images (firmware/rv32, docs/firmware-rv32.md). The images themselves
# are in `all`, so the test command has built them; here:
#   - each image's size report is within its budgets (and printed);
#   - the link's checks bite: a probe project (probe/) built at test time fails over a text budget,
#     over a RAM budget, with soft-float routines and with a static constructor, each naming why,
#     and builds when the same code fits;
#   - the QEMU checks (qemu_check.py): the 16550 driver interrupt-driven on QEMU virt, its output
#     compared byte for byte, and a twin that shows the comparison catches a one-byte difference in
#     the echo; start.S's trap convention (exit status 0, no output).
get_property(images GLOBAL PROPERTY CPSDRIVE_RV32_IMAGES)
foreach(image ${images})
  get_property(elf GLOBAL PROPERTY CPSDRIVE_RV32_IMAGE_${image}_ELF)
  get_property(report GLOBAL PROPERTY CPSDRIVE_RV32_IMAGE_${image}_REPORT)
  cpsdrive_add_program_test(rv32_size_report_${image} LABEL firmware
    COMMAND ${CMAKE_COMMAND} -DNAME=${image} -DELF=${elf} -DREPORT=${report}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_size_report.cmake)
endforeach()

set(probe ${CMAKE_COMMAND} -DPROBE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/probe -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DGENERATOR=${CMAKE_GENERATOR})
set(probe_script -P ${CMAKE_CURRENT_SOURCE_DIR}/build_probe.cmake)
set(probe_work ${CMAKE_CURRENT_BINARY_DIR}/probe)
cpsdrive_add_expected_failure(rv32_image_over_text_budget_fails LABEL firmware
  REGEX "over the text budget: TEXT_BUDGET 1024 bytes [^\n]*exceeded by [0-9]+ bytes"
  COMMAND ${probe} -DCASE=text -DWORK=${probe_work}/text ${probe_script})
cpsdrive_add_expected_failure(rv32_image_over_ram_budget_fails LABEL firmware
  REGEX "over the RAM budget: RAM_BUDGET 4096 bytes [^\n]*exceeded by [0-9]+ bytes"
  COMMAND ${probe} -DCASE=ram -DWORK=${probe_work}/ram ${probe_script})
cpsdrive_add_expected_failure(rv32_image_with_soft_float_fails LABEL firmware
  REGEX "contains soft-float routines \\(__[a-z]+[sd]f"
  COMMAND ${probe} -DCASE=float -DWORK=${probe_work}/float ${probe_script})
cpsdrive_add_expected_failure(rv32_image_with_static_constructor_fails LABEL firmware
  REGEX "static constructors in the image \\(.init_array/.ctors not empty\\)"
  COMMAND ${probe} -DCASE=ctor -DWORK=${probe_work}/ctor ${probe_script})
cpsdrive_add_program_test(rv32_probe_images_that_fit_build LABEL firmware
  COMMAND ${probe} -DCASE=fit -DWORK=${probe_work}/fit ${probe_script})
# The probes share nothing but their parent folder; one at a time keeps two cores free.
set_tests_properties(firmware/rv32_image_over_text_budget_fails firmware/rv32_image_over_ram_budget_fails
                     firmware/rv32_image_with_soft_float_fails firmware/rv32_image_with_static_constructor_fails
                     firmware/rv32_probe_images_that_fit_build PROPERTIES RESOURCE_LOCK rv32_probe)

# The QEMU checks (package qemu-system-misc). A missing QEMU fails the tests, it never skips them.
find_program(CPSDRIVE_QEMU_RV32 qemu-system-riscv32)
if(NOT CPSDRIVE_QEMU_RV32)
  set(CPSDRIVE_QEMU_RV32 qemu-system-riscv32)
endif()
set(qemu_check /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/qemu_check.py --qemu ${CPSDRIVE_QEMU_RV32})
get_property(uart_elf GLOBAL PROPERTY CPSDRIVE_RV32_IMAGE_qemu_uart_selftest_ELF)
set(uart_check ${qemu_check} --elf ${uart_elf} --prompt "type a line: "
               --expected ${CMAKE_CURRENT_SOURCE_DIR}/qemu_uart_expected.txt)
cpsdrive_add_program_test(rv32_qemu_uart_selftest LABEL firmware COMMAND ${uart_check} --input "hello, rv32 on qemu")
cpsdrive_add_expected_failure(rv32_qemu_uart_check_catches_a_wrong_echo LABEL firmware
  REGEX "output differs from the expected text at byte [0-9]+ \\(line [0-9]+\\): expected b.U"
  COMMAND ${uart_check} --input "hello, rv32 on qemv")
get_property(trap_elf GLOBAL PROPERTY CPSDRIVE_RV32_IMAGE_qemu_trap_selftest_ELF)
cpsdrive_add_program_test(rv32_qemu_trap_selftest LABEL firmware COMMAND ${qemu_check} --elf ${trap_elf} --no-output)
