# The bare-metal rv32imc images of the soft microcontroller (docs/firmware-rv32.md).
#
# cpsdrive_add_rv32_image(<name> [PARTS <portable parts...>] SOURCES <extra .cpp/.S...>
#                         [LINKER_SCRIPT <ld>] [DEFINES <d...>] [TEXT_BUDGET <bytes>]
#                         [RAM_BUDGET <bytes>] [STACK_SIZE <bytes>] [ALLOW_FLOAT])
#   Builds <name>.elf (and <name>.map, <name>.size.txt) in the current binary folder with
#   riscv64-unknown-elf-g++, as part of `all`. The rv32 compiler is not the project's compiler, so
#   every object is an add_custom_command (with a depfile, so header edits rebuild it) and the image
#   is the custom target <name>. PARTS are parts registered by cpsdrive_fw_part (their sources and
#   include folders come from its global properties); the part `can` is the generated CAN codec
#   with its packing, checked receive and E2E. The hal headers are always on the include path and
#   CPSDRIVE_FW_HOSTED is never defined: a register access is a volatile load or store.
#
#   The link (firmware/rv32/rv32_link.cmake) fails the build when the image is over its budgets
#   (TEXT_BUDGET: code, constants and the .data image in ROM; RAM_BUDGET: data + bss + STACK_SIZE;
#   defaults: the board's ROM and RAM in board_map.h), needs a soft-float routine (unless
#   ALLOW_FLOAT) or has static constructors (.init_array/.ctors), and writes the size report.
#
# Global properties for the tests: CPSDRIVE_RV32_IMAGES (the names) and, per image,
# CPSDRIVE_RV32_IMAGE_<name>_ELF / _REPORT (absolute paths).
include_guard(GLOBAL)

# This module also serves stand-alone projects (tests/firmware/rv32 builds over-budget images in
# one at test time), so the repository is found from here, not from PROJECT_SOURCE_DIR.
get_filename_component(CPSDRIVE_RV32_REPO ${CMAKE_CURRENT_LIST_DIR}/.. ABSOLUTE)
set(CPSDRIVE_RV32_DIR ${CPSDRIVE_RV32_REPO}/firmware/rv32)

find_program(CPSDRIVE_RV32_CXX riscv64-unknown-elf-g++)
find_program(CPSDRIVE_RV32_NM riscv64-unknown-elf-nm)
find_program(CPSDRIVE_RV32_SIZE riscv64-unknown-elf-size)
foreach(tool CPSDRIVE_RV32_CXX CPSDRIVE_RV32_NM CPSDRIVE_RV32_SIZE)
  if(NOT ${tool})
    message(FATAL_ERROR "${tool} (riscv64-unknown-elf-*) not found: the rv32 firmware images need the "
                        "bare-metal RISC-V toolchain, package gcc-riscv64-unknown-elf (scripts/install-deps.sh)")
  endif()
endforeach()

# The memory map has one definition, board_map.h, which the firmware compiles; the linker gets the
# same numbers from it here (as --defsym), so the two cannot drift apart.
function(cpsdrive_rv32_board_value name out)
  file(STRINGS ${CPSDRIVE_RV32_REPO}/firmware/hal/include/cpsdrive/fw/board_map.h line
       REGEX "constexpr uint32_t ${name} = ")
  if(NOT line MATCHES "= ([0-9a-fA-Fxu* ]+)[^0-9a-fA-Fxu* ]")  # file(STRINGS) escapes the ;
    message(FATAL_ERROR "board_map.h: cannot read fw::board::${name} (expected '${name} = <integer expression>;')")
  endif()
  string(REGEX REPLACE "(0x[0-9a-fA-F]+|[0-9]+)u" "\\1" expr "${CMAKE_MATCH_1}")
  math(EXPR value "${expr}" OUTPUT_FORMAT DECIMAL)
  set(${out} ${value} PARENT_SCOPE)
endfunction()
cpsdrive_rv32_board_value(rom_base CPSDRIVE_RV32_ROM_BASE)
cpsdrive_rv32_board_value(rom_size CPSDRIVE_RV32_ROM_SIZE)
cpsdrive_rv32_board_value(ram_base CPSDRIVE_RV32_RAM_BASE)
cpsdrive_rv32_board_value(ram_size CPSDRIVE_RV32_RAM_SIZE)

# RECIPES.md's verified flags. -misa-spec=2.2 keeps Zicsr inside "i" (csrr/csrw assemble with plain
# rv32imc and the matching libgcc is picked); -nostdinc++ because this target has no C++ library;
# function/data sections so --gc-sections drops what nothing calls. The project's own warning set
# applies to the rv32 build too, where uint32_t is `unsigned long` and int-size assumptions differ.
set(CPSDRIVE_RV32_ARCH_FLAGS -march=rv32imc -misa-spec=2.2 -mabi=ilp32)
set(CPSDRIVE_RV32_CXX_FLAGS
    ${CPSDRIVE_RV32_ARCH_FLAGS} -std=c++20 -Os -ffreestanding -fno-exceptions -fno-rtti
    -fno-threadsafe-statics -fno-use-cxa-atexit -nostdlib -nostdinc++ -ffunction-sections -fdata-sections
    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Werror
    # The soft core's stack is 2 KiB: a function whose frame alone takes a quarter of it fails the
    # build (a large struct built in a temporary did once; tests/firmware/board paints the stack too).
    -Wframe-larger-than=512)

function(cpsdrive_add_rv32_image name)
  cmake_parse_arguments(ARG "ALLOW_FLOAT" "LINKER_SCRIPT;TEXT_BUDGET;RAM_BUDGET;STACK_SIZE"
                        "PARTS;SOURCES;DEFINES" ${ARGN})
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "cpsdrive_add_rv32_image(${name}): unknown arguments ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT ARG_LINKER_SCRIPT)
    set(ARG_LINKER_SCRIPT ${CPSDRIVE_RV32_DIR}/board.ld)
  endif()
  get_filename_component(ARG_LINKER_SCRIPT ${ARG_LINKER_SCRIPT} ABSOLUTE)
  if(NOT ARG_TEXT_BUDGET)
    set(ARG_TEXT_BUDGET ${CPSDRIVE_RV32_ROM_SIZE})
  endif()
  if(NOT ARG_RAM_BUDGET)
    set(ARG_RAM_BUDGET ${CPSDRIVE_RV32_RAM_SIZE})
  endif()
  if(NOT ARG_STACK_SIZE)
    set(ARG_STACK_SIZE 2048)
  endif()
  # A budget is a promise about the board: it cannot be larger than the memory that is there.
  if(ARG_TEXT_BUDGET GREATER CPSDRIVE_RV32_ROM_SIZE OR ARG_RAM_BUDGET GREATER CPSDRIVE_RV32_RAM_SIZE)
    message(FATAL_ERROR "cpsdrive_add_rv32_image(${name}): TEXT_BUDGET ${ARG_TEXT_BUDGET} / RAM_BUDGET "
                        "${ARG_RAM_BUDGET} exceed the board's ROM ${CPSDRIVE_RV32_ROM_SIZE} / RAM "
                        "${CPSDRIVE_RV32_RAM_SIZE}")
  endif()
  if(NOT ARG_STACK_SIZE LESS ARG_RAM_BUDGET)
    message(FATAL_ERROR "cpsdrive_add_rv32_image(${name}): STACK_SIZE ${ARG_STACK_SIZE} leaves nothing of "
                        "RAM_BUDGET ${ARG_RAM_BUDGET}")
  endif()

  # Startup, the freestanding C runtime (memcpy and friends, which g++ may call on its own) and the
  # image's sources; then each part's sources and include folders.
  set(sources ${CPSDRIVE_RV32_DIR}/start.S ${CPSDRIVE_RV32_DIR}/libc/string.cpp)
  foreach(s ${ARG_SOURCES})
    get_filename_component(a ${s} ABSOLUTE)
    list(APPEND sources ${a})
  endforeach()
  set(includes ${CPSDRIVE_RV32_REPO}/firmware/hal/include)
  set(extra_deps)
  foreach(part ${ARG_PARTS})
    if(part STREQUAL "can")
      set(gen ${PROJECT_BINARY_DIR}/firmware/generated)
      set(fw ${CPSDRIVE_RV32_REPO}/firmware)
      list(APPEND sources ${gen}/can_db_raw.cpp ${fw}/src/can_pack.cpp ${fw}/src/can_rx.cpp ${fw}/src/e2e.cpp)
      list(APPEND includes ${gen}/include ${fw}/include)
      list(APPEND extra_deps cpsdrive_fw_can)  # generates can_db_raw.cpp and can_db.h first
      continue()
    endif()
    get_property(known GLOBAL PROPERTY CPSDRIVE_FW_PART_${part}_SOURCES SET)
    if(NOT known)
      message(FATAL_ERROR "cpsdrive_add_rv32_image(${name}): '${part}' is no firmware part "
                          "(cpsdrive_fw_part(${part} ...) must come before the image)")
    endif()
    get_property(part_sources GLOBAL PROPERTY CPSDRIVE_FW_PART_${part}_SOURCES)
    get_property(part_includes GLOBAL PROPERTY CPSDRIVE_FW_PART_${part}_INCLUDES)
    list(APPEND sources ${part_sources})
    list(APPEND includes ${part_includes})
  endforeach()
  list(REMOVE_DUPLICATES sources)
  list(REMOVE_DUPLICATES includes)

  set(flags ${CPSDRIVE_RV32_CXX_FLAGS})
  foreach(d ${includes})
    list(APPEND flags -I${d})
  endforeach()
  # The C headers the freestanding compiler lacks (string.h; it has stdint.h, stddef.h, stdbool.h).
  list(APPEND flags -isystem ${CPSDRIVE_RV32_DIR}/libc/include)
  foreach(d ${ARG_DEFINES})
    list(APPEND flags -D${d})
  endforeach()

  set(objdir ${CMAKE_CURRENT_BINARY_DIR}/${name}.obj)
  file(MAKE_DIRECTORY ${objdir})
  set(objects)
  set(index 0)
  foreach(src ${sources})
    # The index keeps two sources with one file name (drivers/x/x.cpp, board/x/x.cpp) apart.
    get_filename_component(base ${src} NAME)
    set(obj ${objdir}/${index}_${base}.o)
    math(EXPR index "${index} + 1")
    add_custom_command(
      OUTPUT ${obj}
      COMMAND ${CPSDRIVE_RV32_CXX} ${flags} -MD -MF ${obj}.d -c ${src} -o ${obj}
      DEPENDS ${src} ${extra_deps}
      DEPFILE ${obj}.d
      COMMENT "rv32 ${name}: ${base}"
      VERBATIM COMMAND_EXPAND_LISTS)
    list(APPEND objects ${obj})
  endforeach()

  set(elf ${CMAKE_CURRENT_BINARY_DIR}/${name}.elf)
  set(report ${CMAKE_CURRENT_BINARY_DIR}/${name}.size.txt)
  string(REPLACE ";" "|" objects_arg "${objects}")
  string(REPLACE ";" "|" arch_arg "${CPSDRIVE_RV32_ARCH_FLAGS}")
  if(ARG_ALLOW_FLOAT)
    set(allow_float 1)
  else()
    set(allow_float 0)
  endif()
  add_custom_command(
    OUTPUT ${elf} ${report}
    COMMAND ${CMAKE_COMMAND} -DNAME=${name} -DCXX=${CPSDRIVE_RV32_CXX} -DNM=${CPSDRIVE_RV32_NM}
            -DSIZE=${CPSDRIVE_RV32_SIZE} -DARCH=${arch_arg} -DOBJECTS=${objects_arg}
            -DLINKER_SCRIPT=${ARG_LINKER_SCRIPT} -DELF=${elf} -DREPORT=${report}
            -DROM_BASE=${CPSDRIVE_RV32_ROM_BASE} -DRAM_BASE=${CPSDRIVE_RV32_RAM_BASE}
            -DTEXT_BUDGET=${ARG_TEXT_BUDGET} -DRAM_BUDGET=${ARG_RAM_BUDGET} -DSTACK_SIZE=${ARG_STACK_SIZE}
            -DALLOW_FLOAT=${allow_float} -P ${CPSDRIVE_RV32_DIR}/rv32_link.cmake
    DEPENDS ${objects} ${ARG_LINKER_SCRIPT} ${CPSDRIVE_RV32_DIR}/rv32_link.cmake
    COMMENT "rv32 ${name}: linking ${name}.elf (text <= ${ARG_TEXT_BUDGET} B, RAM <= ${ARG_RAM_BUDGET} B)"
    VERBATIM)
  add_custom_target(${name} ALL DEPENDS ${elf} ${report})

  set_property(GLOBAL APPEND PROPERTY CPSDRIVE_RV32_IMAGES ${name})
  set_property(GLOBAL PROPERTY CPSDRIVE_RV32_IMAGE_${name}_ELF ${elf})
  set_property(GLOBAL PROPERTY CPSDRIVE_RV32_IMAGE_${name}_REPORT ${report})
endfunction()
