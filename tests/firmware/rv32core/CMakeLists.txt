# tests/firmware/rv32core: the rv32 instruction-set model (firmware/board/rv32) on small images
# assembled here with the rv32 toolchain: per-instruction results, compressed forms, traps,
# interrupts, wfi, counters, the ELF loader and the finisher; and the differential check of one C
# workload against QEMU (qemu_diff.cmake). docs/firmware-rv32-core.md.
find_program(CPSDRIVE_RV32_GCC riscv64-unknown-elf-gcc)
find_program(CPSDRIVE_QEMU_RV32 qemu-system-riscv32)

if(NOT CPSDRIVE_RV32_GCC)
  cpsdrive_add_program_test(rv32core_needs_the_rv32_toolchain LABEL firmware
    COMMAND ${CMAKE_COMMAND} -DTOOL=${CPSDRIVE_RV32_GCC}
            "-DMESSAGE=riscv64-unknown-elf-gcc not found: the rv32 core's test images cannot be built (Debian package gcc-riscv64-unknown-elf; scripts/install-deps.sh)"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/require_tool.cmake)
  return()
endif()

set(progs_src ${CMAKE_CURRENT_SOURCE_DIR}/progs)
set(progs_dir ${CMAKE_CURRENT_BINARY_DIR}/progs)
file(MAKE_DIRECTORY ${progs_dir})
# RECIPES.md's bare-metal flags; -misa-spec=2.2 keeps csr* and fence.i in rv32imc (zicsr/zifencei
# were split out of I by 20191213). -mno-relax: the linker must not rewrite the 32-bit forms the
# images test into compressed ones.
set(rv32_flags -march=rv32imc -misa-spec=2.2 -mabi=ilp32 -mno-relax -nostdlib -nostartfiles -static
               -T ${progs_src}/link.ld -I${progs_src})
set(rv32_c_flags -O2 -ffreestanding -fno-builtin -fno-tree-loop-distribute-patterns -Wall -Wextra -Werror)

set(images)
function(rv32core_image name)
  set(out ${progs_dir}/${name}.elf)
  set(sources)
  foreach(s ${ARGN})
    list(APPEND sources ${progs_src}/${s})
  endforeach()
  add_custom_command(OUTPUT ${out}
    COMMAND ${CPSDRIVE_RV32_GCC} ${rv32_flags} ${rv32_c_flags} -o ${out} ${sources}
    DEPENDS ${sources} ${progs_src}/link.ld ${progs_src}/rv32test.h
    COMMENT "rv32 test image ${name}.elf" VERBATIM)
  set(images ${images} ${out} PARENT_SCOPE)
endfunction()
foreach(prog alu muldiv loadstore control compressed rvc_pairs traps csr counters count interrupt)
  rv32core_image(${prog} ${prog}.S)
endforeach()
rv32core_image(workload crt0.S workload.c)
rv32core_image(speed crt0.S speed.c)
add_custom_target(rv32core_images DEPENDS ${images})

cpsdrive_add_catch_test(test_rv32core LABEL firmware
  SOURCES test_rv32_alu.cpp test_rv32_memory.cpp test_rv32_control.cpp test_rv32_compressed.cpp
          test_rv32_traps.cpp test_rv32_interrupts.cpp test_rv32_counters.cpp test_rv32_api.cpp
          test_elf_loader.cpp test_test_finisher.cpp
  LIBS cpsdrive_board_rv32)
target_include_directories(test_rv32core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test_rv32core PRIVATE RV32CORE_PROGS_DIR="${progs_dir}")
add_dependencies(test_rv32core rv32core_images)

add_executable(rv32core_run rv32core_run.cpp)
target_include_directories(rv32core_run PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rv32core_run PRIVATE cpsdrive_board_rv32)
cpsdrive_warnings(rv32core_run)
add_dependencies(rv32core_run rv32core_images)

# The differential check against QEMU: fails (never skips) when qemu-system-riscv32 is missing.
cpsdrive_add_program_test(rv32core_matches_qemu LABEL firmware
  COMMAND ${CMAKE_COMMAND} -DQEMU=${CPSDRIVE_QEMU_RV32} -DRUNNER=$<TARGET_FILE:rv32core_run>
          -DELF=${progs_dir}/workload.elf -DWORK=${CMAKE_CURRENT_BINARY_DIR}/qemu_diff -DCALIBRATION=2002
          -P ${CMAKE_CURRENT_SOURCE_DIR}/qemu_diff.cmake)
