#!/usr/bin/env python3
"""Side by side: the paper's low cylinder (h0 = 0.1 m, r0 = 0.2 m) in granvisc's own
axisymmetric module and in the real OpenFOAM, from the same case description.

    python3 examples/side_by_side.py [--cell 0.01] [--model dp] [--t-end 0.5]
                                     [--granvisc build/app/granvisc] [--work DIR] [--procs 1]
                                     [--openfoam-time-step viscous-limit|courant]
                                     [--friction constant|mu_i|mu_i_regularised] [--max-courant C]
                                     [--max-dt S] [--case-args "--mu-s 0.342 --i0 0.069 ..."]

1. granvisc collapse --case cylinder-low --run --models MODEL --cell C --json   (granvisc's module)
2. granvisc collapse --case cylinder-low --openfoam-model MODEL --cell C --openfoam DIR, then DIR/Allrun
   (the plug-in is built first with './Allrun plugin' and not timed)
3. prints one JSON document: runout, final height, steps and wall time of each, the radii
   where the final h(r) falls below 1, 2, 5, 10 and 20 mm ("contours") and the share of the sand
   beyond the runout ("sand_beyond_deposit") in both.
--friction, --max-courant, --max-dt and the --case-args (any of granvisc collapse's case flags,
e.g. the friction law's coefficients) go to both codes (the case they share): e.g. mu(I), or
`--openfoam-time-step courant --max-courant 0.5 --max-dt 2e-4` for both with the same steps.

Runout and final height of the OpenFOAM result are computed as granvisc's module does
(lib/axisym diagnostics.hpp): h(r_i) = sum_j alpha_ij dz, the runout is where h first falls below
the case's runout_threshold going outward (linear between cell centres), the final height is
max h. Needs python3 (standard library only), a built granvisc and OpenFOAM
(tests/foam/install-openfoam.sh). Progress goes to stderr.
"""
import argparse
import json
import math
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from granvisc_examples import (REPO, fail, find_granvisc, install_plugin, log, machine, openfoam_env,  # noqa: E402
                               profile, read_internal_field, run_granvisc, runout_radius, sand_beyond)

H0 = 0.1                                    # the low cylinder's height [m] (the case is fixed here)
LEVELS = [0.001, 0.002, 0.005, 0.01, 0.02]  # deposit contours compared [m]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--cell", type=float, default=0.01, help="cell size [m] (divides 0.5 m and 0.2 m)")
    ap.add_argument("--model", default="dp", choices=["dp", "mc", "mn"])
    ap.add_argument("--t-end", type=float, default=0.5, help="end time [s]")
    ap.add_argument("--procs", type=int, default=1, help="MPI processes for OpenFOAM")
    ap.add_argument("--openfoam-time-step", default="viscous-limit", choices=["viscous-limit", "courant"],
                    help="OpenFOAM's time stepping (granvisc collapse --openfoam-time-step)")
    ap.add_argument("--granvisc", default=os.path.join(REPO, "build", "app", "granvisc"))
    ap.add_argument("--work", help="folder for the OpenFOAM case (default: a temporary one, removed)")
    ap.add_argument("--friction", default="constant", choices=["constant", "mu_i", "mu_i_regularised"],
                    help="friction law of both (mu = sin(phi), Jop et al.'s mu(I), or Barker & Gray's regularised "
                         "mu(I); coefficients: granvisc's defaults unless given in --case-args)")
    ap.add_argument("--case-args", default="",
                    help="more granvisc collapse case flags for both codes, one string (e.g. \"--mu-s 0.342 --i0 0.069\"; a single flag as --case-args=--inviscid-air)")
    ap.add_argument("--max-courant", type=float, help="Courant number limiting dt, both codes (default: the case's)")
    ap.add_argument("--max-dt", type=float, help="largest time step [s], both codes (default: the case's)")
    a = ap.parse_args()

    exe = find_granvisc(a.granvisc)
    common = ["collapse", "--case", "cylinder-low", "--cell", repr(a.cell), "--t-end", repr(a.t_end),
              "--write-times", repr(a.t_end), "--friction", a.friction,
              "--contour-levels", ",".join(repr(round(x / H0, 12)) for x in LEVELS)]
    if a.max_courant is not None:
        common += ["--max-courant", repr(a.max_courant)]
    if a.max_dt is not None:
        common += ["--max-dt", repr(a.max_dt)]
    common += shlex.split(a.case_args)

    # 1. granvisc's module
    log("granvisc collapse --run (%s, %g m cells)" % (a.model, a.cell))
    gv = run_granvisc(exe, common + ["--run", "--models", a.model, "--diagnostics", "none", "--json"])
    r = gv["runs"][0]
    case = gv["case_parameters"]
    result = {
        "case": "cylinder-low", "model": a.model, "friction": a.friction, "cell": a.cell, "t_end": a.t_end,
        "cells": [case["cells_r"], case["cells_z"]], "lube_runout": gv["lube_runout"],
        "friction_parameters": case.get("friction"), "case_args": a.case_args,
        "granvisc": {"runout": r["runout"], "final_height": r["final_height"], "steps": r["steps"],
                     "wall_s": r["wall_s"], "dt_mean": r["dt_mean"], "volume_error": r["volume_error"],
                     "status": r["status"], "threads": gv.get("threads"),
                     "sand_beyond_deposit": r["sand_beyond_deposit"],
                     "contours": [{"h": c["h"], "r": c["r"]} for c in r["contours"]]},
    }

    # 2. OpenFOAM
    work = a.work or tempfile.mkdtemp(prefix="granvisc-side-by-side-")
    os.makedirs(work, exist_ok=True)
    case_dir = os.path.join(work, "openfoam-cylinder-low-" + a.model)
    log("granvisc collapse --openfoam %s" % case_dir)
    fo = run_granvisc(exe, common + ["--openfoam-model", a.model, "--procs", str(a.procs), "--openfoam", case_dir,
                                     "--openfoam-time-step", a.openfoam_time_step, "--force", "--json"])
    env = openfoam_env()
    log("./Allrun plugin (wmake, not timed)")
    t0 = time.monotonic()
    install_plugin(case_dir, env)
    plugin_s = time.monotonic() - t0
    log("./Allrun (blockMesh, setFields, %s)" % fo["solver"])
    t0 = time.monotonic()
    rc = subprocess.run(["./Allrun"], cwd=case_dir, env=env).returncode
    wall = time.monotonic() - t0
    if rc != 0:
        fail("OpenFOAM's Allrun failed, see the logs in %s" % case_dir)
    with open(os.path.join(case_dir, "log." + fo["solver"])) as f:
        solver_log = f.read()
    steps = len(re.findall(r"^Time = ", solver_log, re.M))
    clock = re.findall(r"ClockTime = ([0-9.eE+-]+) s", solver_log)
    times = sorted((float(d), d) for d in os.listdir(case_dir) if re.fullmatch(r"[0-9.eE+-]+", d) and float(d) > 0)
    last = os.path.join(case_dir, times[-1][1])
    alpha = read_internal_field(os.path.join(last, "alpha.sand"))
    nr, nz = fo["cells_r"], fo["cells_z"]
    h = profile(alpha, nr, nz, a.cell)
    volume = sum(h[i] * math.pi * ((i + 1) ** 2 - i ** 2) * a.cell ** 2 for i in range(nr))
    runout = runout_radius(h, a.cell, case["runout_threshold"])
    result["openfoam"] = {
        "runout": runout, "final_height": max(h), "sand_beyond_deposit": sand_beyond(h, a.cell, runout),
        "contours": [{"h": x, "r": runout_radius(h, a.cell, x)} for x in LEVELS],
        "steps": steps, "wall_s": wall, "solver_clock_s": float(clock[-1]) if clock else None,
        "dt_mean": float(times[-1][0]) / steps if steps else None,
        "volume_error": volume / case["sand_volume"] - 1, "t_reached": float(times[-1][0]),
        "solver": fo["solver"], "procs": a.procs, "max_delta_t": fo["max_delta_t"], "time_stepping": fo["time_stepping"], "plugin_build_s": plugin_s,
    }
    result["machine"] = machine()
    if not a.work:
        shutil.rmtree(work, ignore_errors=True)
    print(json.dumps(result, indent=2))


if __name__ == "__main__":
    main()
