# cmake -DNAME=<image> -DCXX=<g++> -DNM=<nm> -DSIZE=<size> -DARCH=<f|f> -DOBJECTS=<o|o> -DLINKER_SCRIPT=<ld>
#       -DELF=<out.elf> -DREPORT=<out.size.txt> -DROM_BASE=<n> -DRAM_BASE=<n> -DTEXT_BUDGET=<n>
#       -DRAM_BUDGET=<n> -DSTACK_SIZE=<n> -DALLOW_FLOAT=<0|1> -P rv32_link.cmake
# Links one rv32 image (cmake/CpsdriveRv32.cmake) and checks it; any failure removes the ELF and the
# report, so a failed image is never taken for a built one:
#   - the budgets: the linker script's regions are sized to them, so ld's "region `ROM' overflowed
#     by N bytes" is turned into a message that names the budget and the overflow;
#   - no soft-float routine from libgcc (the core has no FPU: float code is slow and large there);
#   - no static constructors (.init_array/.ctors), which start.S never runs;
# and writes the size report: riscv64-unknown-elf-size -A, then the totals against the budgets.
cmake_minimum_required(VERSION 3.25)
foreach(v NAME CXX NM SIZE ARCH OBJECTS LINKER_SCRIPT ELF REPORT ROM_BASE RAM_BASE TEXT_BUDGET RAM_BUDGET
          STACK_SIZE ALLOW_FLOAT)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "rv32_link.cmake needs -D${v}=...")
  endif()
endforeach()
string(REPLACE "|" ";" arch "${ARCH}")
string(REPLACE "|" ";" objects "${OBJECTS}")
get_filename_component(map ${ELF} NAME_WE)
get_filename_component(dir ${ELF} DIRECTORY)
set(map ${dir}/${map}.map)

# The explanation goes out as a plain message: FATAL_ERROR re-wraps long lines, which would split
# the budget's name and figures apart for anyone (or any test) reading the output.
function(fail text)
  file(REMOVE ${ELF} ${REPORT})
  message("rv32 image ${NAME}: ${text}")
  message(FATAL_ERROR "rv32 image ${NAME} failed its checks (above)")
endfunction()

execute_process(
  COMMAND ${CXX} ${arch} -nostdlib -Wl,--gc-sections -Wl,--print-memory-usage -Wl,--fatal-warnings
          -Wl,-Map=${map} -T ${LINKER_SCRIPT} -Wl,--defsym=__cpsdrive_rom_base=${ROM_BASE}
          -Wl,--defsym=__cpsdrive_ram_base=${RAM_BASE} -Wl,--defsym=__cpsdrive_text_budget=${TEXT_BUDGET}
          -Wl,--defsym=__cpsdrive_ram_budget=${RAM_BUDGET} -Wl,--defsym=__cpsdrive_stack_size=${STACK_SIZE}
          ${objects} -lgcc -o ${ELF}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}")
if(NOT rc EQUAL 0)
  set(why "")
  if(err MATCHES "region `ROM' overflowed by ([0-9]+) bytes")
    string(APPEND why "over the text budget: TEXT_BUDGET ${TEXT_BUDGET} bytes (code, constants and the "
                      ".data image in ROM) exceeded by ${CMAKE_MATCH_1} bytes\n")
  endif()
  if(err MATCHES "region `RAM' overflowed by ([0-9]+) bytes")
    math(EXPR data_bss "${RAM_BUDGET} - ${STACK_SIZE}")
    string(APPEND why "over the RAM budget: RAM_BUDGET ${RAM_BUDGET} bytes (${STACK_SIZE} of them the stack, "
                      "${data_bss} for .data and .bss) exceeded by ${CMAKE_MATCH_1} bytes\n")
  endif()
  fail("link failed\n${why}${err}")
endif()

# Soft-float routines are libgcc's __<op><mode>f<n> functions: __adddf3, __mulsf3, __extendsfdf2,
# __fixdfsi, __floatsisf, __ltdf2, __unordsf2, ... (mode s/d/t/x: float, double, long double).
execute_process(COMMAND ${NM} --defined-only ${ELF} OUTPUT_VARIABLE symbols RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  fail("${NM} failed")
endif()
string(REGEX MATCHALL "[ \t]__[a-z]+[sdtx]f[0-9]?\n" soft_float "${symbols}")
string(REGEX REPLACE "[ \t\n]" "" soft_float "${soft_float}")
if(soft_float AND NOT ALLOW_FLOAT)
  list(REMOVE_DUPLICATES soft_float)
  list(JOIN soft_float " " soft_float)
  fail("contains soft-float routines (${soft_float}): the core has no FPU, so the firmware uses integer "
       "arithmetic (pass ALLOW_FLOAT to cpsdrive_add_rv32_image to accept them)")
endif()

# Run beside the ELF so the report names the file, not this machine's build folder.
get_filename_component(elf_name ${ELF} NAME)
execute_process(COMMAND ${SIZE} -A ${elf_name} WORKING_DIRECTORY ${dir} OUTPUT_VARIABLE size_out RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  fail("${SIZE} failed")
endif()
# Totals by where a section lives: .data counts twice (its image in ROM, its copy in RAM).
set(text 0)
set(data 0)
set(bss 0)
set(stack 0)
string(REPLACE "\n" ";" lines "${size_out}")
foreach(line ${lines})
  if(NOT line MATCHES "^(\\.[^ ]+) +([0-9]+) +([0-9]+)$")
    continue()
  endif()
  set(section ${CMAKE_MATCH_1})
  set(bytes ${CMAKE_MATCH_2})
  set(addr ${CMAKE_MATCH_3})
  if(section MATCHES "^\\.(init_array|ctors|fini_array|dtors)$" AND bytes GREATER 0)
    fail("has static constructors or destructors (${section}, ${bytes} bytes): the firmware runs none")
  endif()
  if(addr EQUAL 0)
    continue()  # not loaded: .comment, .riscv.attributes, debug information
  endif()
  if(section STREQUAL ".stack")
    math(EXPR stack "${stack} + ${bytes}")
  elseif(section MATCHES "^\\.s?bss")
    math(EXPR bss "${bss} + ${bytes}")
  elseif(section MATCHES "^\\.s?data")
    math(EXPR data "${data} + ${bytes}")
  elseif(addr GREATER_EQUAL ROM_BASE AND addr LESS RAM_BASE)
    math(EXPR text "${text} + ${bytes}")
  else()
    fail("section ${section} at ${addr} is neither ROM nor RAM: the size report cannot place it")
  endif()
endforeach()
math(EXPR rom_used "${text} + ${data}")
math(EXPR ram_used "${data} + ${bss} + ${stack}")
if(rom_used GREATER TEXT_BUDGET OR ram_used GREATER RAM_BUDGET)
  fail("over budget: ROM ${rom_used} of TEXT_BUDGET ${TEXT_BUDGET}, RAM ${ram_used} of RAM_BUDGET ${RAM_BUDGET}")
endif()
math(EXPR rom_free "${TEXT_BUDGET} - ${rom_used}")
math(EXPR ram_free "${RAM_BUDGET} - ${ram_used}")

# The last two lines are for machines (tests/firmware/rv32/check_size_report.cmake): budget <what>
# <used> <budget>.
file(WRITE ${REPORT}
     "${size_out}"
     "image ${NAME}: text ${text} + data ${data} in ROM, data ${data} + bss ${bss} + stack ${stack} in RAM\n"
     "ROM ${rom_used} of ${TEXT_BUDGET} bytes (${rom_free} free), "
     "RAM ${ram_used} of ${RAM_BUDGET} bytes (${ram_free} free)\n"
     "budget text ${rom_used} ${TEXT_BUDGET}\n"
     "budget ram ${ram_used} ${RAM_BUDGET}\n")
message("rv32 image ${NAME}: ROM ${rom_used}/${TEXT_BUDGET} B, RAM ${ram_used}/${RAM_BUDGET} B (stack ${stack})")
