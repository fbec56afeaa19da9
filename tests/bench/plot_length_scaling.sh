#!/usr/bin/env bash
# The length-scaling table and figure of docs/performance.md from the JSON output of
# bench_length_family (--benchmark_out=FILE --benchmark_out_format=json). Several files may
# be given: a later file's run of the same engine, length and operation replaces an
# earlier one (so a three-step-only run can be added to a run of the other engines).
# Writes OUT/length-scaling.png (default docs/figures), OUT/data/length-scaling.dat and
# prints the Markdown tables (length x operation: Newton iterations, CPU and wall time; the
# exponent of the CPU time's growth with the length).
# CPU time is plotted: every run is on 1 thread, and on the shared machine the wall time
# also counts the other users' load.
# Usage: tests/bench/plot_length_scaling.sh [--out DIR] FILE.json...
set -euo pipefail
out="docs/figures"
if [ "${1:-}" = "--out" ]; then out="$2"; shift 2; fi
[ $# -ge 1 ] || { echo "usage: $0 [--out DIR] FILE.json..." >&2; exit 2; }
mkdir -p "$out/data"
dat="$out/data/length-scaling.dat"
python3 - "$dat" "$@" <<'PY'
import json, sys
dat, files = sys.argv[1], sys.argv[2:]
runs = {}
for f in files:
    for b in json.load(open(f))["benchmarks"]:
        engine, km, op = [s.strip() for s in b["label"].split("/")]
        scale = {"s": 1.0, "ms": 1e-3, "us": 1e-6, "ns": 1e-9}[b["time_unit"]]
        runs[(engine, float(km.split()[0]), op)] = dict(
            cpu=b["cpu_time"] * scale, wall=b["real_time"] * scale, it=int(b["newton_iterations"]),
            conv=int(b["converged"]), hook=b["hook_load_kN"])
engines = list(dict.fromkeys(k[0] for k in runs))
lengths = sorted({k[1] for k in runs})
ops = list(dict.fromkeys(k[2] for k in runs))
# One block per engine: length, mean CPU s and wall s per operation, and the CPU time
# that linear growth from the engine's shortest string would give.
with open(dat, "w") as f:
    for e in engines:
        f.write(f'"{e}"\n')
        first = None
        for L in lengths:
            rs = [runs[(e, L, o)] for o in ops if (e, L, o) in runs]
            if rs:
                cpu = sum(r['cpu'] for r in rs) / len(rs)
                first = first or (L, cpu)
                wall = sum(r['wall'] for r in rs) / len(rs)
                f.write(f"{L} {cpu:.6g} {wall:.6g} {first[1] * L / first[0]:.6g}\n")
        f.write("\n\n")
print("| engine | length | " + " | ".join(ops) + " |")
print("| --- | --- | " + " | ".join("---" for _ in ops) + " |")
for e in engines:
    for L in lengths:
        if not any((e, L, o) in runs for o in ops):
            continue
        cells = []
        for o in ops:
            r = runs.get((e, L, o))
            if r is None:
                cells.append("-")
                continue
            it = f"{r['it']} it, " if r["it"] else ""
            nc = "" if r["conv"] else " (not converged)"
            cells.append(f"{it}{r['cpu']:.3g} / {r['wall']:.3g} s, {r['hook']:.2f} kN{nc}")
        print(f"| {e} | {L:g} km | " + " | ".join(cells) + " |")
# The growth exponent p of CPU time ~ length^p, a least-squares fit of log time against log
# length over every length an engine ran (1: linear), per operation.
import math
print()
print("| engine | " + " | ".join(ops) + " | lengths |")
print("| --- | " + " | ".join("---" for _ in ops) + " | --- |")
for e in engines:
    cells, count = [], 0
    for o in ops:
        pts = [(math.log(L), math.log(runs[(e, L, o)]["cpu"])) for L in lengths if (e, L, o) in runs]
        count = max(count, len(pts))
        if len(pts) < 2:
            cells.append("-")
            continue
        mx = sum(x for x, _ in pts) / len(pts)
        my = sum(y for _, y in pts) / len(pts)
        slope = sum((x - mx) * (y - my) for x, y in pts) / sum((x - mx) ** 2 for x, _ in pts)
        cells.append(f"{slope:.2f}")
    print(f"| {e} | " + " | ".join(cells) + f" | {count} |")
PY
gnuplot <<GP
set terminal pngcairo size 900,600 font ",11"
set output "$out/length-scaling.png"
set title "erd-10km family: CPU time per operation (mean of 3) against string length, 1 thread"
set xlabel "string length (km)"
set ylabel "CPU time per operation (s)"
set logscale xy
set xrange [2:25]
set xtics (2.5, 5, 10, 15, 20)
set key right bottom Left reverse box opaque
set grid
set datafile missing "?"
n = $(grep -c '^"' "$dat")
# dashed: linear growth from each engine's shortest string (cost proportional to length)
plot for [i=0:n-1] "$dat" index i using 1:2 with linespoints lw 2 pt 7 lc i+1 title columnheader(1), \
     for [i=0:n-1] "$dat" index i using 1:4 with lines dt 2 lc i+1 notitle
GP
echo "wrote $out/length-scaling.png and $dat" >&2
