#!/usr/bin/env python3
"""What accuracy costs in `granvisc shallow` (issue 3): --nz, --nx, --x-stretch, --rtol and
--transient-steady-tol sweeps.

Runs the built binary with --json (python3 standard library only) and prints Markdown tables:
  1D mode       error against the exact Bagnold profile, wall time, IDA steps;
  quasi-2D mode (transient formulation, the default) error against the finest run (outlet
                depth, basal shear stress, max|theta|, MN - DP difference), wall time, IDA steps,
                for N_z, N_x (uniform and stretched stations), rtol and the steady tolerance;
                the reduced march formulation for comparison;
  the 7-epsilon x 3-model sweep at N_z = 64 on 1 and 2 threads.

Usage: python3 examples/shallow_accuracy.py [--exe build/app/granvisc] [--quick]
"""
import argparse
import json
import subprocess
import sys
import time


def run(exe, args):
    t0 = time.perf_counter()
    p = subprocess.run([exe, "shallow", "--json"] + args, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    if p.returncode != 0:
        sys.exit(f"granvisc shallow {' '.join(args)} failed ({p.returncode}): {p.stderr.strip()}")
    return json.loads(p.stdout), wall


def ratio_order(prev, cur, factor=2.0):
    import math
    if prev is None or not (prev > 0 and cur > 0):
        return ""
    return f"{math.log(prev / cur) / math.log(factor):.2f}"


def one_d(exe, nzs, rtols):
    print("### 1D mode: error against Bagnold (max |u - u_exact| / u_s)\n")
    print("| N_z | rtol | error | observed order | IDA steps | Jacobians | solver wall [s] |")
    print("|---:|---:|---:|---:|---:|---:|---:|")
    prev = None
    for nz in nzs:
        d, _ = run(exe, ["--mode", "1d", "--models", "dp", "--nz", str(nz)])
        r = d["runs"][0]
        print(f"| {nz} | 1e-6 | {r['error_max_rel']:.3e} | {ratio_order(prev, r['error_max_rel'])} | "
              f"{r['steps']} | {r['stats']['jacobian_evals']} | {r['wall_s']:.3f} |")
        prev = r["error_max_rel"]
    for rt in rtols:
        d, _ = run(exe, ["--mode", "1d", "--models", "dp", "--nz", "128", "--rtol", str(rt)])
        r = d["runs"][0]
        print(f"| 128 | {rt:g} | {r['error_max_rel']:.3e} |  | {r['steps']} | "
              f"{r['stats']['jacobian_evals']} | {r['wall_s']:.3f} |")
    print()


def q2d_quantities(d):
    runs = {r["model"]: r for r in d["runs"]}
    dp = runs["dp"]
    return {"h_out": dp["depth_out"], "tau_out": dp["basal_shear_stress_out"],
            "lode": dp["lode_max_deg"], "mn_diff": runs["mn"]["basal_shear_rel_diff_vs_dp"],
            "steps": sum(r["steps"] for r in d["runs"]),
            "wall": sum(r["wall_s"] for r in d["runs"])}


def q2d_table(exe, base, label, values, extra, fine_index=-1):
    """One table: a knob over `values`, errors against the run at values[fine_index]."""
    res = []
    for v in values:
        d, _ = run(exe, base + extra(v))
        res.append((v, q2d_quantities(d)))
    fine = res[fine_index][1]
    print(f"| {label} | rel. error h_out | rel. error tau_b,out | max abs(theta) [deg] | MN-DP tau_b | IDA steps | solver wall [s] |")
    print("|---:|---:|---:|---:|---:|---:|---:|")
    prev = None
    for v, q in res:
        eh = abs(q["h_out"] / fine["h_out"] - 1)
        et = abs(q["tau_out"] / fine["tau_out"] - 1)
        ref = q is fine
        print(f"| {v} | {'(reference)' if ref else f'{eh:.2e}'} | {'' if ref else f'{et:.2e}'} | {q['lode']:.4f} | "
              f"{q['mn_diff']:.4e} | {q['steps']} | {q['wall']:.3f} |")
    print()
    return res


def orders(res, key):
    """Observed orders of the successive changes of `key` (ratio 2 refinements)."""
    import math
    vals = [q[key] for _, q in res]
    d = [abs(b - a) for a, b in zip(vals, vals[1:])]
    return ", ".join(f"{math.log(a / b, 2):.2f}" for a, b in zip(d, d[1:]) if a > 0 and b > 0)


def quasi2d(exe, nzs, nxs, rtols, stols, eps):
    base = ["--eps", str(eps), "--models", "dp,mn", "--threads", "1"]
    print(f"### quasi-2D, transient formulation (eps = {eps}, DP and MN): error against the finest run\n")
    print("N_z (N_x = 16, x-stretch 10):\n")
    q2d_table(exe, base, "N_z", nzs, lambda v: ["--nz", str(v)])
    for stretch in (1, 10):
        print(f"N_x (N_z = 64, x-stretch {stretch}):\n")
        res = q2d_table(exe, base + ["--x-stretch", str(stretch)], "N_x", nxs, lambda v: ["--nx", str(v)])
        print(f"observed orders of the successive changes (N_x doubling): h_out {orders(res, 'h_out')}; "
              f"max abs(theta) {orders(res, 'lode')}\n")
    print("rtol (N_z = 64, N_x = 16):\n")
    q2d_table(exe, base, "rtol", rtols, lambda v: ["--nz", "64", "--rtol", str(v)])
    print("steady tolerance (N_z = 64, N_x = 16):\n")
    q2d_table(exe, base, "transient-steady-tol", stols, lambda v: ["--nz", "64", "--transient-steady-tol", str(v)])
    print(f"### quasi-2D, the reduced march (viscosity without D_xx, no hydrostatic gradient; eps = {eps})\n")
    q2d_table(exe, base + ["--formulation", "march"], "N_z", [16, 64, 256], lambda v: ["--nz", str(v)])


def sweep_timing(exe):
    print("### The 7-eps x 3-model sweep at N_z = 64\n")
    print("| threads | sweep wall [s] (library) | process wall [s] | lode_exponent | eps_threshold |")
    print("|---:|---:|---:|---:|---:|")
    for th in (1, 2):
        d, wall = run(exe, ["--nz", "64", "--threads", str(th)])
        thr = d["eps_threshold"]
        print(f"| {th} | {d['wall_s']:.3f} | {wall:.3f} | {d['lode_exponent']:.3f} | "
              f"{'null' if thr is None else f'{thr:.3f}'} |")
    print()


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--exe", default="build/app/granvisc")
    ap.add_argument("--quick", action="store_true", help="smaller sweeps (for a smoke run)")
    a = ap.parse_args()
    if a.quick:
        one_d(a.exe, [16, 32, 64], [1e-4, 1e-6])
        quasi2d(a.exe, [16, 32, 64], [4, 8, 16], [1e-4, 1e-6], [1e-4, 1e-6], 0.01)
    else:
        one_d(a.exe, [16, 32, 64, 128, 256, 512, 1024], [1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8])
        quasi2d(a.exe, [16, 32, 64, 128, 256, 512], [4, 8, 16, 32, 64, 128], [1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8],
                [1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8], 0.01)
    sweep_timing(a.exe)


if __name__ == "__main__":
    main()
