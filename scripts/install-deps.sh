#!/usr/bin/env bash
# Installs the Debian 12 packages cpsdrive needs, only those missing. Safe to run again.
# Runs apt-get as root (directly, or through sudo when it is there).
# Usage: scripts/install-deps.sh [--bench]   (--bench: also the tools of the optional benchmarks)
set -euo pipefail

packages=(
  cmake ninja-build g++ make          # build
  libeigen3-dev                       # float golden model
  libboost-dev                        # Boost.Asio (host side)
  catch2                              # unit tests (Catch2 v2)
  libbenchmark-dev                    # Google Benchmark
  python3                             # synthesizability checker, report scripts
  libpng-dev                          # PNG frames of the simulator's top-down renderer
  libcli11-dev                        # CLI11: option parsing and subcommands of the cpsdrive CLI
  nlohmann-json3-dev                  # nlohmann-json: the --json output of the CLI and the hls tools
  user-mode-linux                     # Linux kernel as a process: real vcan for SocketCAN tests in CI
  kmod                                # insmod, loads UML's can/vcan modules inside the guest
  iproute2                            # ip link: creates and raises vcan interfaces in the guest
  can-utils                           # candump/cansend for the vcan smoke and HIL tests
  python3-can                         # python-can: independent SocketCAN peer (Debian /usr/bin/python3)
  python3-canmatrix                   # DBC reader: generates the firmware CAN codec at build time, checks it
  gcc-riscv64-unknown-elf             # bare-metal rv32 compiler: the raw CAN path must build without soft-float
  qemu-system-misc                    # qemu-system-riscv32: runs the rv32 images (the QEMU check of the UART driver)
  clang                               # clang++ with libFuzzer: the fuzz stage (scripts/fuzz.sh, docs/fuzzing.md)
  libclang-rt-14-dev                  # clang's runtimes: libFuzzer, ASan and UBSan for the fuzz targets
  python3-matplotlib                  # the paper's figures and the learning curves (scripts/plot-figures.py)
  verilator                           # rtl/: lint, and the Verilated RTL the firmware's drivers are co-simulated on
  yosys                               # rtl/: synthesis (synth_ice40, generic synth) for the cell budget
  nextpnr-ice40                       # rtl/: place and route of the iCE40 netlist, the Fmax estimate
  fpga-icestorm                       # rtl/: nextpnr-ice40's chip database (iCE40 HX8K)
  sigrok-cli                          # rtl/: decodes the RTL UART's waveform, an independent check of the bytes
)

# The optional benchmarks' tools: large, and never needed by the build or the test command.
if [ "${1:-}" = "--bench" ]; then
  packages+=(
    torcs                             # TORCS 1.3.7 itself: the yardstick of sim/bench/torcs_compare.py
    linux-perf                        # perf record/report: profiling the simulator's step
    python3-torch                     # PyTorch 1.13: the anchor of the update-step benchmarks
    libopenblas0-pthread              # ... with OpenBLAS, as the anchor was measured (hls/bench/torch_train_step.py)
  )
elif [ $# -gt 0 ]; then
  echo "install-deps: unknown argument '$1' (usage: scripts/install-deps.sh [--bench])" >&2
  exit 2
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

as_root=()
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then
    as_root=(sudo)
  else
    echo "install-deps: missing packages (${missing[*]}) and not root; run as root" >&2
    exit 1
  fi
fi

echo "install-deps: installing ${missing[*]}"
"${as_root[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
