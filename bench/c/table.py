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


def number(token):
    """Whether `token` is a number of the harness's tables (or its "n/a")."""
    return token == "n/a" or re.fullmatch(r"[\d.]+", token) is not None


def table(path, column=0):
    """(implementation, variant) -> the number in `column` (0: the first), from one of the
    harness's text tables (`name variant… number… [isa…]`)."""
    rows = {}
    if not os.path.exists(path):
        return rows
    for line in open(path).read().splitlines()[1:]:
        tokens = line.split()
        first = next((i for i in range(2, len(tokens)) if number(tokens[i])), None)
        if first is None:
            continue
        numbers = []
        for token in tokens[first:]:
            if not number(token):
                break
            numbers.append(token)
        if len(numbers) > column and numbers[column] != "n/a":
            rows[(tokens[0], " ".join(tokens[1:first]))] = float(numbers[column])
    return rows


paths = sorted(glob.glob(f"{RESULTS}/time_native*.txt"))
if not paths:
    sys.exit(f"table.py: no timing results in {RESULTS}")
runs = [table(f) for f in paths]
keys = set().union(*runs)
ns = {k: statistics.median(r[k] for r in runs if k in r) for k in keys}
# The fastest sample of every process: on a loaded machine the medians carry the load,
# the minimums much less of it.
fastest = [table(f, 1) for f in paths]
ns_min = {k: min(r[k] for r in fastest if k in r) for k in keys}
instructions = table(f"{RESULTS}/callgrind.txt")


def best(d, variant):
    peers = [(d[(p, variant)], p) for p in PEERS if (p, variant) in d]
    return min(peers) if peers else (None, "-")


def cell(value, peer):
    return "-" if value is None or peer is None else f"{value:.0f} ({value / peer:.2f})"


print(f"swingarm's C and Rust vs the best peer, one run ({len(runs)} timing processes); "
      "value (ratio to the best peer)")
columns = [("median ns", ns), ("min ns", ns_min), ("instructions", instructions)]
print("| variant | " + " | ".join(f"best peer {c} | C | Rust" for c, _ in columns) + " |")
print("|---|" + "---|---|---|" * len(columns))
for v in VARIANTS:
    cells = []
    for _, d in columns:
        b, p = best(d, v)
        cells += [f"{b:.0f} {p}" if b else "-"]
        cells += [cell(d.get((name, v)), b) for _, name in OURS]
    print(f"| {v} | " + " | ".join(cells) + " |")
