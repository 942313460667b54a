# CPSDRIVE_SANITIZE=ON builds every target with AddressSanitizer and UndefinedBehaviorSanitizer.
# UBSan is made fatal so that a test that triggers undefined behaviour fails instead of printing.
if(CPSDRIVE_SANITIZE)
  # -g1 (line tables): what ASan's and UBSan's reports need, and a quarter of the compile time of -g
  # less; the asan preset compiles at -O1 (ASan's own advice) for the same reason.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=address,undefined)
endif()

# CPSDRIVE_FUZZ=ON (clang): every target is instrumented for libFuzzer's coverage and checked by ASan
# and UBSan; only the fuzz targets themselves link libFuzzer (tests/fuzz/CMakeLists.txt).
if(CPSDRIVE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CPSDRIVE_FUZZ=ON needs clang (CMAKE_CXX_COMPILER=clang++): libFuzzer is part of clang")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
