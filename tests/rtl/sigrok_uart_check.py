#!/usr/bin/env python3
"""Decodes the RTL UART's serial output from a Verilator VCD with sigrok-cli's UART protocol decoder
and checks it gives exactly the bytes the firmware sent.

sigrok-cli's VCD reader skips a file with multi-bit signals, so the trace is first cut down to the one
signal (the top's `sout`). usage: sigrok_uart_check.py VCD BYTES [--baud 115200]
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile


def single_signal_vcd(src, dst, name):
    """Copies the VCD header and the value changes of the first 1-bit signal called `name`."""
    ident = None
    with open(src) as f, open(dst, "w") as out:
        in_header = True
        for line in f:
            if in_header:
                line = line.strip() + "\n"
                if line.startswith("$var"):
                    parts = line.split()
                    # $var wire 1 <id> <name> $end
                    if ident is None and parts[2] == "1" and parts[4] == name:
                        ident = parts[3]
                        out.write(f"$var wire 1 {ident} {name} $end\n")
                    continue
                if line.startswith("$scope") or line.startswith("$upscope"):
                    continue
                out.write(line)
                if line.startswith("$enddefinitions"):
                    if ident is None:
                        raise SystemExit(f"sigrok_uart_check: no 1-bit signal '{name}' in {src}")
                    in_header = False
                continue
            if line.startswith("#") or line.startswith("$"):
                out.write(line)
            elif line.strip()[1:] == ident and line[0] in "01xz":
                out.write(line)
    return ident


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("vcd")
    ap.add_argument("bytes")
    ap.add_argument("--baud", type=int, default=115200)
    ap.add_argument("--signal", default="sout")
    a = ap.parse_args()
    with open(a.bytes, "rb") as f:
        expected = f.read()
    with tempfile.TemporaryDirectory(prefix="sigrok_uart_") as work:
        cut = os.path.join(work, "sout.vcd")
        single_signal_vcd(a.vcd, cut, a.signal)
        cmd = ["sigrok-cli", "-I", "vcd", "-i", cut, "-P", f"uart:rx={a.signal}:baudrate={a.baud}",
               "-A", "uart=rx-data"]
        proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        sys.stderr.write(proc.stderr)
        raise SystemExit(f"sigrok_uart_check: sigrok-cli failed (exit {proc.returncode})")
    decoded = bytes(int(m, 16) for m in re.findall(r"^uart-1: ([0-9A-Fa-f]{2})$", proc.stdout, re.M))
    if decoded != expected:
        print(f"sigrok_uart_check: sigrok-cli decoded {len(decoded)} bytes {decoded!r}\n"
              f"                   the firmware sent {len(expected)} bytes {expected!r}", file=sys.stderr)
        return 1
    print(f"sigrok_uart_check: sigrok-cli's UART decoder read the {len(expected)} bytes the firmware sent")
    return 0


if __name__ == "__main__":
    sys.exit(main())
