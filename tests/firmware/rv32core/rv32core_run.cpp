// tests/firmware/rv32core: runs an rv32 test image on rv32_core the way QEMU's virt board runs it
// with -bios none -kernel: RAM at 0x80000000, the console at 0x10000000 (its bytes go to stdout),
// the finisher at 0x100000 (its status is the exit status, as QEMU's). Used by the differential
// check (qemu_diff.cmake) and for the speed note (--stats).
//
//   rv32core_run [--stats] [--max-instructions N] <image.elf>
//
// Exit status: the finisher's (0 pass, the fail code otherwise); 124 when the instruction bound
// was reached first, 125 when the core halted otherwise (a double fault), 2 for a usage or load error.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <string>

#include "cpsdrive/board/board_bus.hpp"
#include "cpsdrive/board/elf_loader.hpp"
#include "cpsdrive/board/memory_region.hpp"
#include "cpsdrive/board/rv32_core.hpp"
#include "cpsdrive/board/test_finisher.hpp"
#include "test_console.hpp"

namespace {

using namespace cpsdrive::board;

int usage() {
  std::fprintf(stderr, "usage: rv32core_run [--stats] [--max-instructions N] <image.elf>\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  bool stats = false;
  std::uint64_t max_instructions = 2000000000ull;
  std::string image;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--stats") {
      stats = true;
    } else if (arg == "--max-instructions" && i + 1 < argc) {
      max_instructions = std::strtoull(argv[++i], nullptr, 10);
    } else if (!arg.empty() && arg[0] != '-' && image.empty()) {
      image = arg;
    } else {
      return usage();
    }
  }
  if (image.empty()) return usage();

  board_bus bus;
  memory_region ram("ram", 1u << 20, false);  // QEMU virt has more; 1 MiB holds every test image
  test_finisher finisher;
  testing::test_console console;
  bus.map(0x80000000u, ram.size(), ram);
  bus.map(test_finisher::qemu_virt_base, test_finisher::window, finisher);
  bus.map(testing::test_console::qemu_virt_base, testing::test_console::window, console);
  rv32_core core(bus);
  core.stop_on_finish(finisher);
  try {
    core.reset(load_elf(bus, image));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rv32core_run: %s\n", e.what());
    return 2;
  }

  // Wall time and this process's CPU time: on a shared machine only the latter measures the model.
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  core.run(max_instructions);
  const double cpu_seconds = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::fwrite(console.output().data(), 1, console.output().size(), stdout);
  std::fflush(stdout);
  if (stats) {
    std::fprintf(stderr,
                 "rv32core_run: %llu instructions, %llu cycles in %.3f s wall, %.3f s CPU: %.1f million "
                 "instructions per CPU second\n",
                 static_cast<unsigned long long>(core.instret()),
                 static_cast<unsigned long long>(core.cycles()), seconds, cpu_seconds,
                 cpu_seconds > 0 ? static_cast<double>(core.instret()) / cpu_seconds / 1e6 : 0.0);
  }
  if (finisher.finished()) return finisher.exit_code();
  if (!core.halted()) {
    std::fprintf(stderr, "rv32core_run: %s: no finisher write within %llu instructions (pc 0x%08x)\n",
                 image.c_str(), static_cast<unsigned long long>(max_instructions), core.pc());
    return 124;
  }
  std::uint32_t mcause = 0, mepc = 0, mtval = 0;
  core.read_csr(rv32::csr::mcause, &mcause);
  core.read_csr(rv32::csr::mepc, &mepc);
  core.read_csr(rv32::csr::mtval, &mtval);
  std::fprintf(stderr, "rv32core_run: %s: halted at pc 0x%08x (mcause 0x%x, mepc 0x%08x, mtval 0x%08x)\n",
               image.c_str(), core.pc(), mcause, mepc, mtval);
  return 125;
}
