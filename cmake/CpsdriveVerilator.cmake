# cpsdrive_verilated_model(<library> PREFIX <Vname> TOP <module> SOURCES <files...>
#                          [PARAMS <NAME=value>...] [WAIVERS <file.vlt>] [TRACE])
# Verilates one top module into <library> (a static library that may hold several models; the
# Verilator runtime is added once). The model is verilated with -Wall, so a lint warning fails the
# build unless the block's checked-in waiver file covers it. PREFIX names the generated class, so
# one module verilated with two parameter sets gives two classes (Vuart16550_axil_s2, ..._s0).
# Generated code is third-party code: it gets no project warnings, and compiles at -O2 whatever the
# preset (Verilator's advice; -O3 costs compile time for no speed on these small models).
find_package(verilator 5.006 REQUIRED HINTS /usr/share/verilator)

# The Verilator runtime (verilated.cpp and its kin), compiled once for every model library:
# verilate() adds it to each library it fills, and a second library (the mutant's) would compile it again.
function(cpsdrive_verilator_runtime_only_once library)
  get_target_property(sources ${library} SOURCES)
  set(runtime ${sources})
  list(FILTER sources EXCLUDE REGEX "^${VERILATOR_ROOT}/include/.*\\.cpp$")
  list(FILTER runtime INCLUDE REGEX "^${VERILATOR_ROOT}/include/.*\\.cpp$")
  set_property(TARGET ${library} PROPERTY SOURCES ${sources})
  if(NOT TARGET cpsdrive_verilator_runtime)
    add_library(cpsdrive_verilator_runtime STATIC ${runtime})
    target_include_directories(cpsdrive_verilator_runtime SYSTEM PUBLIC ${VERILATOR_ROOT}/include
                                                                        ${VERILATOR_ROOT}/include/vltstd)
    target_compile_definitions(cpsdrive_verilator_runtime PRIVATE VM_COVERAGE=0 VM_SC=0 VM_TRACE=1
                                                                  VM_TRACE_VCD=1 VM_TRACE_FST=0)
    target_compile_options(cpsdrive_verilator_runtime PRIVATE -O2)
    find_package(Threads REQUIRED)
    target_link_libraries(cpsdrive_verilator_runtime PUBLIC Threads::Threads)
  endif()
  target_link_libraries(${library} PUBLIC cpsdrive_verilator_runtime)
endfunction()

function(cpsdrive_verilated_model library)
  cmake_parse_arguments(ARG "TRACE" "PREFIX;TOP" "SOURCES;PARAMS;WAIVERS" ${ARGN})
  if(NOT ARG_PREFIX OR NOT ARG_TOP OR NOT ARG_SOURCES)
    message(FATAL_ERROR "cpsdrive_verilated_model(${library}): PREFIX, TOP and SOURCES are required")
  endif()
  # Traces are dumped in ns (10 per board cycle): the VCD's timescale says so, for the tools that read it
  # (sigrok-cli takes its sample rate from it).
  set(args -Wall --x-assign fast --x-initial fast -O3 --timescale-override 1ns/1ns
           -I${PROJECT_SOURCE_DIR}/rtl/common)
  foreach(p IN LISTS ARG_PARAMS)
    list(APPEND args -G${p})
  endforeach()
  set(trace)
  if(ARG_TRACE)
    set(trace TRACE)
  endif()
  verilate(${library} ${trace} PREFIX ${ARG_PREFIX} TOP_MODULE ${ARG_TOP}
           SOURCES ${ARG_WAIVERS} ${ARG_SOURCES} VERILATOR_ARGS ${args} OPT_FAST -O2 OPT_SLOW -O1 OPT_GLOBAL -O2)
endfunction()
