#!/usr/bin/env python3
"""Synthesizes one rtl/ block with yosys (synth_ice40 and the generic synth), places and routes the
iCE40 netlist with nextpnr-ice40 for an Fmax estimate, and checks the cell counts against the
checked-in budget (rtl/synth/cell_budget.json). Writes a JSON report (atomically) and prints one
line per figure.

usage: rtl_synth.py --block NAME --top MODULE --out REPORT.json [--nextpnr] [--budget FILE]
                    [--param NAME=VALUE ...] SOURCES...
Exit status: 0 within budget, 1 over budget or a tool failed (the message names which), 2 bad usage.
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile

FLIP_FLOP = re.compile(r"^SB_DFF")
GENERIC_FLIP_FLOP = re.compile(r"^\$_S?DFFE?_")


def run(cmd, what):
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        sys.stderr.write(proc.stdout[-4000:] + proc.stderr[-4000:])
        raise SystemExit(f"rtl_synth: {what} failed (exit {proc.returncode}): {' '.join(cmd[:3])} ...")
    return proc


def yosys_stat(sources, top, params, synth, workdir, json_out=None):
    stat_file = os.path.join(workdir, f"stat_{synth.split()[0]}.json")
    reads = "; ".join(f"read_verilog -I{os.path.dirname(sources[0])} {s}" for s in sources)
    chparams = "".join(f"; chparam -set {k} {v} {top}" for k, v in params)
    script = f"{reads}{chparams}; {synth} -flatten -top {top}"
    if json_out:
        script += f" -json {json_out}"
    script += f"; tee -q -o {stat_file} stat -json"
    run(["yosys", "-q", "-p", script], f"yosys {synth}")
    with open(stat_file) as f:
        stat = json.load(f)
    return stat["design"]["num_cells_by_type"], stat["design"]["num_cells"]


def nextpnr_fmax(netlist, workdir):
    log = os.path.join(workdir, "nextpnr.log")
    run(["nextpnr-ice40", "--hx8k", "--package", "ct256", "--json", netlist, "--freq", "100",
         "--pcf-allow-unconstrained", "--timing-allow-fail", "--seed", "1", "--quiet", "--log", log], "nextpnr-ice40")
    fmax = None
    with open(log) as f:
        for line in f:
            m = re.search(r"Max frequency for clock\s+'[^']*clk[^']*':\s+([0-9.]+) MHz", line)
            if m:
                fmax = float(m.group(1))  # the last report is the one after routing
    if fmax is None:
        raise SystemExit("rtl_synth: nextpnr-ice40 reported no Fmax for the clock")
    return fmax


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--block", required=True)
    ap.add_argument("--top", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--budget")
    ap.add_argument("--nextpnr", action="store_true")
    ap.add_argument("--param", action="append", default=[])
    ap.add_argument("sources", nargs="+")
    a = ap.parse_args()
    params = []
    for p in a.param:
        if "=" not in p:
            ap.error(f"--param {p}: expected NAME=VALUE")
        params.append(tuple(p.split("=", 1)))

    with tempfile.TemporaryDirectory(prefix="rtl_synth_") as work:
        netlist = os.path.join(work, "ice40.json")
        ice40, ice40_total = yosys_stat(a.sources, a.top, params, "synth_ice40", work, netlist)
        generic, generic_total = yosys_stat(a.sources, a.top, params, "synth", work)
        report = {
            "block": a.block,
            "top": a.top,
            "ice40": {
                "cells": ice40_total,
                "luts": ice40.get("SB_LUT4", 0),
                "flip_flops": sum(n for t, n in ice40.items() if FLIP_FLOP.match(t)),
                "carries": ice40.get("SB_CARRY", 0),
                "rams": ice40.get("SB_RAM40_4K", 0),
                "by_type": ice40,
            },
            "generic": {"cells": generic_total,
                        "flip_flops": sum(n for t, n in generic.items() if GENERIC_FLIP_FLOP.match(t)),
                        "by_type": generic},
        }
        if a.nextpnr:
            report["ice40"]["fmax_mhz"] = nextpnr_fmax(netlist, work)

    tmp = a.out + ".part"
    with open(tmp, "w") as f:
        json.dump(report, f, indent=1, sort_keys=True)
    os.replace(tmp, a.out)

    i = report["ice40"]
    line = (f"{a.block}: iCE40 {i['luts']} LUT4, {i['flip_flops']} flip-flops, {i['carries']} carries, "
            f"{i['rams']} RAM4K; generic {report['generic']['cells']} cells")
    if "fmax_mhz" in i:
        line += f"; Fmax {i['fmax_mhz']:.1f} MHz (hx8k)"
    print(line)

    if a.budget:
        with open(a.budget) as f:
            budget = json.load(f).get(a.block)
        if budget is None:
            raise SystemExit(f"rtl_synth: {a.budget} has no budget for block '{a.block}'")
        over = []
        for key, limit in budget.items():
            if key == "comment":
                continue
            have = i["luts"] if key == "luts" else i["flip_flops"] if key == "flip_flops" else \
                report["generic"]["cells"] if key == "generic_cells" else None
            if have is None:
                raise SystemExit(f"rtl_synth: unknown budget key '{key}' for block '{a.block}'")
            if have > limit:
                over.append(f"{key} {have} > budget {limit}")
        if over:
            print(f"rtl_synth: {a.block} over its cell budget: " + "; ".join(over), file=sys.stderr)
            return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
