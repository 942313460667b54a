# Fuzz targets of every parser and decoder that takes outside bytes (docs/fuzzing.md). One source
# each, defining LLVMFuzzerTestOneInput. Two builds of the same sources:
# - CPSDRIVE_FUZZ=ON (clang, scripts/fuzz.sh, build/fuzz): libFuzzer programs fuzz_<name>, with
#   ASan + UBSan; the project code they link is instrumented by CpsdriveSanitizers.cmake.
# - otherwise (g++, presets default and asan): replay programs fuzz_<name>_replay on a small main
#   (replay_main.cpp) and one CTest each, label fuzz, that replays the committed seed corpus and
#   regression inputs, so every crash ever found stays fixed without clang.
set(cpsdrive_fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR})

# The SCR codec depends on nothing but the standard library: compiled into its targets, so they do
# not pull in the simulator that cpsdrive_host_scr links.
add_library(cpsdrive_fuzz_scr_codec STATIC ${PROJECT_SOURCE_DIR}/host/src/scr/scr_codec.cpp)
target_include_directories(cpsdrive_fuzz_scr_codec PUBLIC ${PROJECT_SOURCE_DIR}/host/include)
cpsdrive_warnings(cpsdrive_fuzz_scr_codec)

function(cpsdrive_add_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  if(CPSDRIVE_FUZZ)
    add_executable(${name} ${name}.cpp)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
    set(exe ${name})
  else()
    add_executable(${name}_replay ${name}.cpp replay_main.cpp)
    set(exe ${name}_replay)
    add_test(NAME fuzz/${name}_replay
             COMMAND ${exe} ${cpsdrive_fuzz_dir}/corpus/${name} ${cpsdrive_fuzz_dir}/regressions/${name})
    set_tests_properties(fuzz/${name}_replay PROPERTIES LABELS fuzz)
  endif()
  target_link_libraries(${exe} PRIVATE ${ARG_LIBS})
  cpsdrive_warnings(${exe})
endfunction()

cpsdrive_add_fuzz_target(fuzz_scr_init LIBS cpsdrive_fuzz_scr_codec)
cpsdrive_add_fuzz_target(fuzz_scr_controls LIBS cpsdrive_fuzz_scr_codec)
cpsdrive_add_fuzz_target(fuzz_candump_line LIBS cpsdrive_host_can)
cpsdrive_add_fuzz_target(fuzz_track_text LIBS cpsdrive_sim_track)
cpsdrive_add_fuzz_target(fuzz_can_rx LIBS cpsdrive_fw_messages)
cpsdrive_add_fuzz_target(fuzz_weight_image LIBS cpsdrive_hls)
cpsdrive_add_fuzz_target(fuzz_rl_states LIBS cpsdrive_host_rl_platoon cpsdrive_host_rl_fixed)
cpsdrive_add_fuzz_target(fuzz_ecu_frames LIBS cpsdrive_fw_app_core cpsdrive_fw_messages)
cpsdrive_add_fuzz_target(fuzz_telemetry LIBS cpsdrive_fw_app_core)
cpsdrive_add_fuzz_target(fuzz_elf_image LIBS cpsdrive_board_rv32)

# The generator of the seed files that come from project code (tracks, CAN frames, weight image, the
# ECU's step sequences, telemetry records, a minimal rv32 ELF).
add_executable(fuzz_make_seeds make_seeds.cpp)
target_link_libraries(fuzz_make_seeds PRIVATE cpsdrive_sim_track cpsdrive_fw_messages cpsdrive_hls
  cpsdrive_host_rl_platoon cpsdrive_host_rl_fixed cpsdrive_fw_app_core)
cpsdrive_warnings(fuzz_make_seeds)

# The committed seed corpus is what fuzz_make_seeds writes now (a format change regenerates it).
cpsdrive_add_program_test(seeds_are_current LABEL fuzz
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/seeds_are_current.sh $<TARGET_FILE:fuzz_make_seeds>
          ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
