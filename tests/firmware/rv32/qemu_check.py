#!/usr/bin/python3
"""Runs an rv32 image on QEMU's riscv32 virt machine and checks its UART output byte for byte.

    qemu_check.py --qemu qemu-system-riscv32 --elf qemu_uart_selftest.elf \
        --prompt 'type a line: ' --input 'hello, rv32 on qemu' --expected qemu_uart_expected.txt
    qemu_check.py --qemu qemu-system-riscv32 --elf qemu_trap_selftest.elf --no-output

QEMU's NS16550A is on the script's stdin and stdout (-serial stdio). The input line (plus '\\n')
is written only once the prompt has come out: the image has initialised its UART by then (the
driver resets the RX FIFO in its init, so earlier bytes could be lost). Passes when QEMU exits
with status 0 (the image's SiFive test device write) and everything it printed equals the expected
file exactly (--no-output: nothing at all). The timeout only turns a hang into a failure: a run
takes well under a second. Standard library only.
"""

import argparse
import difflib
import os
import select
import shutil
import subprocess
import sys
import time


def run_qemu(qemu, elf, prompt, line, timeout):
    """Returns (exit status or None on timeout, stdout bytes, stderr bytes)."""
    cmd = [qemu, "-M", "virt", "-bios", "none", "-kernel", elf, "-nographic", "-serial", "stdio", "-monitor", "none"]
    proc = subprocess.Popen(cmd, stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    out = bytearray()
    err = bytearray()
    sent = False
    deadline = time.monotonic() + timeout
    streams = {proc.stdout.fileno(): out, proc.stderr.fileno(): err}
    while streams:
        left = deadline - time.monotonic()
        if left <= 0:
            proc.kill()
            proc.wait()
            return None, bytes(out), bytes(err)
        ready, _, _ = select.select(list(streams), [], [], left)
        for fd in ready:
            chunk = os.read(fd, 4096)
            if not chunk:
                del streams[fd]
                continue
            streams[fd].extend(chunk)
        if not sent and prompt is not None and prompt in out:
            try:
                proc.stdin.write(line)
                proc.stdin.flush()
            except BrokenPipeError:
                pass  # QEMU has already gone: its status and output tell why
            sent = True
    status = proc.wait(timeout=max(1.0, deadline - time.monotonic()))
    try:
        proc.stdin.close()
    except BrokenPipeError:
        pass
    return status, bytes(out), bytes(err)


def describe_difference(expected, actual):
    """The first differing byte and a line diff, for a failure message."""
    n = next((i for i, (a, b) in enumerate(zip(expected, actual)) if a != b), min(len(expected), len(actual)))
    line = expected[:n].count(b"\n") + 1
    text = [f"output differs from the expected text at byte {n} (line {line}): "
            f"expected {expected[n:n + 24]!r}, got {actual[n:n + 24]!r}"]
    diff = difflib.unified_diff(expected.decode("latin-1").splitlines(True), actual.decode("latin-1").splitlines(True),
                                "expected", "qemu output")
    text.extend(d.rstrip("\n") for d in diff)
    return "\n".join(text)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--qemu", required=True, help="qemu-system-riscv32 (package qemu-system-misc)")
    ap.add_argument("--elf", required=True)
    ap.add_argument("--prompt", help="the text after which the image reads its line")
    ap.add_argument("--input", help="the line to type after the prompt (a '\\n' is added)")
    expect = ap.add_mutually_exclusive_group(required=True)
    expect.add_argument("--expected", help="file with the exact expected output")
    expect.add_argument("--no-output", action="store_true", help="the image prints nothing")
    ap.add_argument("--timeout", type=float, default=60.0)
    args = ap.parse_args()
    if (args.prompt is None) != (args.input is None):
        ap.error("--prompt and --input go together")

    qemu = shutil.which(args.qemu)
    if qemu is None:
        print(f"FAIL: {args.qemu} not found: scripts/install-deps.sh installs qemu-system-misc")
        return 1
    if not os.path.isfile(args.elf):
        print(f"FAIL: no image {args.elf} (it is built by the build's `all`)")
        return 1
    expected = b""
    if args.expected is not None:
        with open(args.expected, "rb") as f:
            expected = f.read()
    prompt = args.prompt.encode() if args.prompt is not None else None
    line = args.input.encode() + b"\n" if args.input is not None else b""

    status, out, err = run_qemu(qemu, args.elf, prompt, line, args.timeout)
    print("qemu output:\n" + out.decode("latin-1"), flush=True)
    if err:
        print("qemu stderr:\n" + err.decode("latin-1"), flush=True)
    if status is None:
        where = "" if prompt is None else "; the prompt never came" if prompt not in out else "; after the input line"
        print(f"FAIL: QEMU still running after {args.timeout:g} s (killed){where}")
        return 1
    ok = True
    if out != expected:
        print("FAIL: " + describe_difference(expected, out))
        ok = False
    if status != 0:
        print(f"FAIL: QEMU exited with status {status} (the image's fail code), not 0")
        ok = False
    if ok:
        print(f"ok: {len(out)} bytes exactly as expected, QEMU exit status 0")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
