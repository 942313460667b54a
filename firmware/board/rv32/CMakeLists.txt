# firmware/board/rv32: the instruction-set model of the board's soft core (RV32IMC + Zicsr, machine
# mode), the ELF loader that puts an rv32 image into the board's memories, and the SiFive test
# finisher that ends a test image's run as QEMU's virt board does (docs/firmware-rv32-core.md).
add_library(cpsdrive_board_rv32 STATIC
  src/rv32_core.cpp
  src/rv32_execute.cpp
  src/rv32_csr.cpp
  src/rv32_rvc.cpp
  src/elf_loader.cpp
  src/test_finisher.cpp)
target_include_directories(cpsdrive_board_rv32 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cpsdrive_board_rv32 PUBLIC cpsdrive_board_core)
cpsdrive_warnings(cpsdrive_board_rv32)
