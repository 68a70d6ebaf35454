#!/usr/bin/env python3
"""What the aspect-ratio sweep `granvisc collapse --sweep-aspect` gives and costs at each
resolution (issue 22): for every --sweep-cells N, the full sweep (a = 0.25 ... 4, DP, MC, MN,
the low cylinder's volume held fixed) and, per a and model, the normalised runout
(r_inf - r0)/r0 against Lube et al.'s law, the final height against theirs, MC and MN against
DP; then per resolution the threshold a, the log-log slopes below and above a = 1.7, the number
of runs, the wall time and the CPU time of the sweep; with --parallel, the same coarse sweep as
2 collapses at a time on 1 thread each and as 1 at a time on 2 threads.

Runs the built binary with --json (python3 standard library only) and prints Markdown tables.

Usage: python3 examples/collapse_sweep_accuracy.py [--exe build/app/granvisc] [--cells 10,20]
       [--aspect 0.25,0.5,1,1.5,2,3,4] [--parallel] [--quick]
  --quick   a = 0.5, 2 at 6 cells, DP and MN only (a few seconds; the smoke test)
"""
import argparse
import json
import resource
import subprocess
import sys
import time


def sweep(exe, cells, aspect, models, workers, threads):
    cmd = [exe, "collapse", "--sweep-aspect", aspect, "--sweep-cells", str(cells), "--models", models,
           "--sweep-workers", str(workers), "--threads", str(threads), "--json"]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.monotonic()
    p = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.monotonic() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if p.returncode != 0:
        sys.exit(f"{' '.join(cmd)} failed ({p.returncode}): {p.stderr.strip()}")
    d = json.loads(p.stdout)
    d["_wall"] = wall
    d["_cpu"] = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return d


def pct(x):
    return "-" if x is None else f"{100 * x:+.1f}%"


def num(x, f="{:.3f}"):
    return "-" if x is None else f.format(x)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--exe", default="build/app/granvisc")
    ap.add_argument("--cells", default="10,20")
    ap.add_argument("--aspect", default="0.25,0.5,1,1.5,2,3,4")
    ap.add_argument("--models", default="dp,mc,mn")
    ap.add_argument("--parallel", action="store_true")
    ap.add_argument("--quick", action="store_true")
    o = ap.parse_args()
    if o.quick:
        o.cells, o.aspect, o.models = "6", "0.5,2", "dp,mn"
    cells = [float(c) for c in o.cells.split(",")]
    res = [(c, sweep(o.exe, c if c != int(c) else int(c), o.aspect, o.models, 2, 1)) for c in cells]

    head = " | ".join(f"{c:g} cells: (r-r0)/r0, vs Lube, h_inf/r0 vs Lube, vs DP (runout; body)" for c, _ in res)
    print("#### Per a and model: the normalised runout against Lube et al.'s law\n")
    print(f"| a | Lube (r-r0)/r0 | model | {head} |")
    print("|---" * (3 + len(res)) + "|")
    first = res[0][1]
    for ia, pt in enumerate(first["points"]):
        for im, run in enumerate(pt["runs"]):
            cols = []
            for _, d in res:
                p = d["points"][ia]
                r = p["runs"][im]
                dd = r["deposit_difference"]
                body = None
                if dd is not None:
                    ch = [c["change"] for c in dd["contours"] if c["change"] is not None]
                    body = max(ch, key=abs) if ch else None
                vs = "" if dd is None else f"; {pct(dd['runout'])}; {pct(body)}"
                cols.append(f"{num(r['relative_runout'])}, {pct(r['runout_vs_lube'])}, "
                            f"{num(r['final_height_over_r0'])} {pct(r['final_height_vs_lube'])}{vs}")
            a = f"{pt['a']:g}" if im == 0 else ""
            lube = f"{pt['lube_relative_runout']:.3f}" if im == 0 else ""
            print(f"| {a} | {lube} | {run['model']} | " + " | ".join(cols) + " |")
    print("\n#### Per resolution: threshold, regimes, cost\n")
    print("| cells per shorter of h0, r0 | runs | a_threshold (runout; body) | slopes below / above a = 1.7 (Lube: 1 / 0.5) "
          "| auto agrees | wall [s] | CPU [s] |")
    print("|---|---|---|---|---|---|---|")
    for c, d in res:
        slopes = ", ".join(f"{s['model']} {num(s['below'], '{:.2f}')} / {num(s['above'], '{:.2f}')}"
                           for s in d["regime"]["slopes"])
        runs = sum(len(p["runs"]) for p in d["points"])
        th = (f"{num(d['a_threshold'], '{:.3g}')} ({num(d['a_threshold_runout'], '{:.3g}')}; "
              f"{num(d['a_threshold_body'], '{:.3g}')})")
        print(f"| {c:g} | {runs} | {th} | {slopes} | "
              f"{sum(p['auto']['agrees'] for p in d['points'])}/{len(d['points'])} | {d['_wall']:.1f} | {d['_cpu']:.1f} |")
    if o.parallel:
        c = cells[0]
        c = int(c) if c == int(c) else c
        print("\n#### Both cores: collapses at a time against threads within one (the first resolution)\n")
        print("| workers x threads | wall [s] | CPU [s] |")
        print("|---|---|---|")
        for w, t in ((2, 1), (1, 2), (1, 1)):
            d = sweep(o.exe, c, o.aspect, o.models, w, t)
            print(f"| {w} x {t} | {d['_wall']:.1f} | {d['_cpu']:.1f} |")


if __name__ == "__main__":
    main()
