"""The C and the Rust beside the best peer, from one run of bench/peer_c.sh: per variant the
median ns per evaluation (the median of the timing processes' medians, -march=native) and
the instructions per evaluation (callgrind; C and C++ at x86-64-v3, Rust at x86-64-v2, the
bench's ISAs), and each one's ratio to the best peer (< 1: fewer).

Usage: OUT=target/peer-bench-c python3 bench/c/table.py"""
import glob
import os
import re
import statistics
import sys

OUT = os.environ.get("OUT") or sys.exit("table.py: set OUT to the run's work directory")
RESULTS = os.path.join(OUT, "results")
VARIANTS = ["all_tgh", "all_tg", "all_t", "j2_tgh", "j2_tg", "j2_t"]
PEERS = ["symforce_cpp", "symforce_rust", "wrenfold", "wrenfold_nosym", "casadi_cse",
         "casadi_nocse", "sympy_ccode"]
OURS = [("C", "swingarm_c"), ("Rust", "swingarm")]


def table(path):
    """(implementation, variant) -> number, from one of the harness's text tables."""
    rows = {}
    if not os.path.exists(path):
        return rows
    for line in open(path).read().splitlines()[1:]:
        m = re.match(r"(\S+)\s+(.+?)\s+([\d.]+|n/a)\s", line + " ")
        if m and m.group(3) != "n/a":
            rows[(m.group(1), m.group(2).strip())] = float(m.group(3))
    return rows


runs = [table(f) for f in sorted(glob.glob(f"{RESULTS}/time_native*.txt"))]
if not runs:
    sys.exit(f"table.py: no timing results in {RESULTS}")
keys = set().union(*runs)
ns = {k: statistics.median(r[k] for r in runs if k in r) for k in keys}
instructions = table(f"{RESULTS}/callgrind.txt")


def best(d, variant):
    peers = [(d[(p, variant)], p) for p in PEERS if (p, variant) in d]
    return min(peers) if peers else (None, "-")


def cell(value, peer):
    return "-" if value is None or peer is None else f"{value:.0f} ({value / peer:.2f})"


print(f"swingarm's C and Rust vs the best peer, one run ({len(runs)} timing processes); "
      "value (ratio to the best peer)")
print("| variant | best peer ns | C ns | Rust ns | best peer instr | C instr | Rust instr |")
print("|---|---|---|---|---|---|---|")
for v in VARIANTS:
    bn, pn = best(ns, v)
    bi, pi = best(instructions, v)
    cells = [f"{bn:.0f} {pn}" if bn else "-"]
    cells += [cell(ns.get((name, v)), bn) for _, name in OURS]
    cells += [f"{bi:.0f} {pi}" if bi else "-"]
    cells += [cell(instructions.get((name, v)), bi) for _, name in OURS]
    print(f"| {v} | " + " | ".join(cells) + " |")
