#!/usr/bin/env python3
"""What accuracy costs in `granvisc collapse --run`: --cell, --time-scheme with --max-courant and
--max-dt, --viscosity-corrections, --rel-tol-momentum/--rel-tol-pressure and --advection sweeps of
the low cylinder (DP, t = 0.5 s), and what the two modelling options (--wall-viscosity,
--momentum-transport) change.

Runs the built binary with --json --diagnostics none (python3 standard library only) and
prints Markdown tables. For every run: the runout r_inf (h < 1 mm), where the final h(r) falls
below 5, 10 and 20 mm (the body of the deposit, less sensitive to the one-cell-thick front than r_inf),
their change against the previous row (cell sizes) or against the most accurate row (the other
knobs), steps (redone), CG iterations per step, and the solver's wall time.

Usage: python3 examples/collapse_accuracy.py [--exe build/app/granvisc] [--threads 2] [--quick]
  --quick   cells 10 and 5 mm only, the other knobs at 10 mm (a few seconds; the smoke test)
"""
import argparse
import json
import subprocess
import sys


def run(exe, args, threads):
    cmd = [exe, "collapse", "--case", "cylinder-low", "--run", "--models", "dp", "--json",
           "--diagnostics", "none", "--threads", str(threads)] + args
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"granvisc collapse {' '.join(args)} failed ({p.returncode}): {p.stderr.strip()}")
    r = json.loads(p.stdout)["runs"][0]
    # the summary's contours: where the final h falls below 5, 10, 20% of h0 (5, 10, 20 mm)
    r["body"] = [c["r"] for c in r["contours"]]
    return r


def rel(a, b):
    return f"{(a / b - 1) * 100:+.2f}%"


def table(exe, threads, label, values, extra, reference=None):
    """One knob over `values`; changes against the previous row (reference None) or row `reference`."""
    res = [(v, run(exe, extra(v), threads)) for v in values]
    print(f"| {label} | runout [m] | change | h = 5, 10, 20 mm at [m] | change | h_inf [m] | steps (redone) "
          f"| CG its/step mom., p | wall [s] |")
    print("|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for k, (v, r) in enumerate(res):
        if reference is None:
            base = res[k - 1][1] if k > 0 else None
        else:
            base = res[reference][1] if k != reference % len(res) else None
        d1 = rel(r["runout"], base["runout"]) if base else ("(reference)" if reference is not None else "")
        d2 = ", ".join(rel(a, b) for a, b in zip(r["body"], base["body"])) if base else ""
        body = ", ".join(f"{x:.4f}" for x in r["body"])
        print(f"| {v} | {r['runout']:.4f} | {d1} | {body} | {d2} | {r['final_height']:.4f} | "
              f"{r['steps']} ({r['rejected_steps']}) | {r['momentum_iterations_per_step']:.1f}, "
              f"{r['pressure_iterations_per_step']:.1f} | {r['wall_s']:.2f} |")
    print()
    return res


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--exe", default="build/app/granvisc")
    ap.add_argument("--threads", type=int, default=2, help="passed to --threads (results do not depend on it)")
    ap.add_argument("--quick", action="store_true", help="coarse sweeps only (a smoke run)")
    a = ap.parse_args()
    cells = ["1/100", "1/200"] if a.quick else ["1/200", "1/400", "1/600", "1/800"]
    knob_cell = "1/100" if a.quick else "1/400"
    mm = {"1/100": "10", "1/200": "5", "1/400": "2.5", "1/600": "1.67", "1/800": "1.25"}

    print("#### Cell size (the defaults: BDF2, Courant 0.5, tolerances 1e-8, TVD): change against the previous row\n")
    table(a.exe, a.threads, "cell [m]", cells, lambda v: ["--cell", v])
    cell_args = ["--cell", knob_cell]
    # the time knobs together: the reference is the run whose halving moves no contour by more
    # than the solution's own noise (tests/bench/README.md: the time-converged references)
    steps = {"euler, Courant 1": ["--time-scheme", "euler", "--max-courant", "1"],
             "euler, Courant 0.5": ["--time-scheme", "euler", "--max-courant", "0.5"],
             "bdf2, Courant 1": ["--max-courant", "1"],
             "bdf2, Courant 0.5 (defaults)": [],
             "bdf2, Courant 0.25, dt <= 2e-4 s": ["--max-courant", "0.25", "--max-dt", "2e-4"],
             "bdf2, Courant 0.125, dt <= 1e-4 s": ["--max-courant", "0.125", "--max-dt", "1e-4"]}
    if a.quick:
        del steps["euler, Courant 0.5"], steps["bdf2, Courant 0.25, dt <= 2e-4 s"]
    print(f"#### Time scheme and step (cell {mm[knob_cell]} mm): change against the finest steps\n")
    table(a.exe, a.threads, "time steps", list(steps), lambda v: cell_args + steps[v], reference=-1)
    # where the sand is slow (the release from rest, the stopping) the largest step bounds dt
    max_dts = ["5e-3", "1e-3"] if a.quick else ["5e-3", "2e-3", "1e-3", "5e-4"]
    print(f"#### Largest time step (cell {mm[knob_cell]} mm, the defaults otherwise): change against {max_dts[-1]} s\n")
    table(a.exe, a.threads, "max dt [s]", max_dts, lambda v: cell_args + ["--max-dt", v], reference=-1)
    print(f"#### Picard corrections of the lagged viscosity per step (cell {mm[knob_cell]} mm): change against 2\n")
    table(a.exe, a.threads, "corrections", [0, 1, 2], lambda v: cell_args + ["--viscosity-corrections", str(v)],
          reference=-1)
    print(f"#### Linear-solver tolerance, both systems (cell {mm[knob_cell]} mm): change against 1e-10\n")
    table(a.exe, a.threads, "rel. residual", [1e-6, 1e-7, 1e-8, 1e-10],
          lambda v: cell_args + ["--rel-tol-momentum", str(v), "--rel-tol-pressure", str(v)], reference=-1)
    print(f"#### Momentum advection scheme (cell {mm[knob_cell]} mm): change against TVD\n")
    table(a.exe, a.threads, "advection", ["upwind", "tvd"], lambda v: cell_args + ["--advection", v], reference=-1)
    print(f"#### Modelling options (cell {mm[knob_cell]} mm): change against the defaults (last row)\n")
    options = {"--wall-viscosity cell-mean": ["--wall-viscosity", "cell-mean"],
               "--momentum-transport conservative": ["--momentum-transport", "conservative"],
               "(defaults)": []}
    table(a.exe, a.threads, "option", list(options), lambda v: cell_args + options[v], reference=-1)


if __name__ == "__main__":
    main()
