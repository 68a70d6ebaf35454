#!/usr/bin/env python3
"""Does OpenFOAM's Courant time stepping converge in dt? The low cylinder (DP) in OpenFOAM
(`--openfoam-time-step courant`, maxCo 0.5) with a list of largest steps, beside granvisc's module.

    python3 examples/openfoam_time_step.py [--cell 0.005] [--max-dt 2e-4,2e-5] [--t-end 0.1]
                                           [--times 0.05,0.1] [--granvisc build/app/granvisc]
                                           [--work DIR] [--procs 1]

Without the momentum predictor, interFoam only relaxes the viscous term in its pressure
correctors, so its error grows with the viscous number nu_max dt / cell^2 (8 at 5 mm and 2e-4 s,
72 at 1.67 mm). This script shows it: for each max-dt it writes and runs the case, and prints for
each output time
  z_c    the centre height of the deposit profile, int h^2/2 dA / int h dA [mm] (50 mm at the
         start; the potential energy released per unit weight is 50 mm - z_c for a compact pile),
  r(h)   where h(r) first falls below 1, 2, 5, 10 and 20 mm [m],
and the same for granvisc (`--run`, Courant 0.5, the smallest max-dt given), both through the
same definition h(r_i) = sum_j alpha_ij dz. Markdown on stdout, progress on stderr. Needs
python3, a built granvisc and OpenFOAM (tests/foam/install-openfoam.sh).
"""
import argparse
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from granvisc_examples import (REPO, fail, find_granvisc, install_plugin, log, machine, openfoam_env,  # noqa: E402
                               profile, read_internal_field, run_granvisc, runout_radius, time_dirs)

LEVELS = [0.001, 0.002, 0.005, 0.01, 0.02]


def centre_height(h):
    """int h^2/2 dA / int h dA over columns i (dA ~ r_i = (i + 1/2) cell); NaN without sand."""
    area = sum(x * (i + 0.5) for i, x in enumerate(h))
    return sum(x * x / 2 * (i + 0.5) for i, x in enumerate(h)) / area if area > 0 else float("nan")


def row(label, steps, wall, h, cell):
    return "| %s | %s | %s | %.2f | %s |" % (label, steps, wall, 1e3 * centre_height(h),
                                            " | ".join("%.4f" % runout_radius(h, cell, l) for l in LEVELS))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--cell", type=float, default=0.005, help="cell size [m] (divides 0.5 m and 0.2 m)")
    ap.add_argument("--max-dt", default="2e-4,2e-5", help="OpenFOAM's largest steps [s], comma-separated")
    ap.add_argument("--t-end", type=float, default=0.1, help="end time [s]")
    ap.add_argument("--times", default="0.05,0.1", help="output times [s], comma-separated (t-end added)")
    ap.add_argument("--procs", type=int, default=1, help="MPI processes for OpenFOAM")
    ap.add_argument("--granvisc", default=os.path.join(REPO, "build", "app", "granvisc"))
    ap.add_argument("--work", help="folder for the cases (default: a temporary one, removed)")
    a = ap.parse_args()
    try:
        dts = sorted(set(float(x) for x in a.max_dt.split(",")), reverse=True)
        times = sorted(set([float(x) for x in a.times.split(",")] + [a.t_end]))
    except ValueError as e:
        fail("--max-dt and --times take comma-separated numbers: %s" % e)
    if not all(math.isfinite(v) for v in dts + times + [a.cell, a.t_end]) or any(d <= 0 for d in dts) or \
            any(t <= 0 or t > a.t_end for t in times):
        fail("expected max-dt > 0 and output times in (0, t-end]")
    exe = find_granvisc(a.granvisc)
    work = a.work or tempfile.mkdtemp(prefix="granvisc-openfoam-dt-")
    os.makedirs(work, exist_ok=True)
    env = openfoam_env()
    common = ["collapse", "--case", "cylinder-low", "--cell", repr(a.cell), "--t-end", repr(a.t_end),
              "--write-times", ",".join(repr(t) for t in times), "--max-courant", "0.5"]

    results = {t: [] for t in times}  # time -> table rows
    plugin = None
    for dt in dts:
        case_dir = os.path.join(work, "openfoam-dt-%g" % dt)
        log("OpenFOAM, max-dt %g s: %s" % (dt, case_dir))
        fo = run_granvisc(exe, common + ["--max-dt", repr(dt), "--openfoam-time-step", "courant", "--procs",
                                         str(a.procs), "--openfoam", case_dir, "--force", "--json"])
        plugin = install_plugin(case_dir, env, plugin)  # built once, not timed
        t0 = time.monotonic()
        if subprocess.run(["./Allrun"], cwd=case_dir, env=env).returncode != 0:
            fail("OpenFOAM's Allrun failed, see the logs in %s" % case_dir)
        wall = time.monotonic() - t0
        with open(os.path.join(case_dir, "log." + fo["solver"])) as f:
            steps = sum(1 for line in f if line.startswith("Time = "))
        nu_dt = fo["scene"]["material"]["nu_max"] * dt / a.cell ** 2
        written = time_dirs(case_dir)
        for t in times:
            d = [name for tw, name in written.items() if abs(tw - t) < 1e-9]
            if not d:
                fail("OpenFOAM wrote no time %g in %s" % (t, case_dir))
            h = profile(read_internal_field(os.path.join(case_dir, d[0], "alpha.sand")), fo["cells_r"], fo["cells_z"],
                        a.cell)
            results[t].append(row("OpenFOAM, max-dt %g s (nu_max dt / cell^2 = %.3g)" % (dt, nu_dt), steps,
                                  "%.0f" % wall, h, a.cell))

    out = os.path.join(work, "granvisc")
    log("granvisc --run, max-dt %g s: %s" % (min(dts), out))
    gv = run_granvisc(exe, common + ["--max-dt", repr(min(dts)), "--run", "--models", "dp", "--diagnostics",
                                     "profiles", "--out", out, "--force", "--json"])
    r = gv["runs"][0]
    with open(os.path.join(out, "profiles.csv")) as f:
        lines = [l.strip().split(",") for l in f if l.strip()]
    head = lines[0]
    for t in times:
        name = "h_m_dp_end" if abs(t - a.t_end) < 1e-12 else "h_m_dp_t=%g" % t
        if name not in head:
            fail("granvisc's %s/profiles.csv has no column %s" % (out, name))
        col = head.index(name)
        h = [float(l[col]) for l in lines[1:]]
        results[t].append(row("granvisc, max-dt %g s" % min(dts), r["steps"], "%.1f" % r["wall_s"], h, a.cell))

    print("Low cylinder, DP, %g m cells, Courant 0.5; OpenFOAM serial unless --procs; %s, %d cores.\n"
          % (a.cell, machine()["cpu"], machine()["cores"]))
    for t in times:
        print("#### t = %g s\n" % t)
        print("| run | steps (to t_end) | wall [s] | z_c [mm] | " + " | ".join("r(h=%g mm) [m]" % (1e3 * l) for l in LEVELS)
              + " |")
        print("|---|---:|---:|---:|" + "---:|" * len(LEVELS))
        print("\n".join(results[t]) + "\n")
    if not a.work:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
