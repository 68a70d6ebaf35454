#!/usr/bin/env python3
"""What accuracy costs in granvisc, Basilisk and OpenFOAM: error against CPU time, one core each.

    python3 examples/accuracy_cost.py [--granvisc build/app/granvisc]
                                      [--sheet-driver build/tests/bench/bench_sliding_sheet]
                                      [--data examples/accuracy_cost_openfoam.json] [--rerun-openfoam]
                                      [--basilisk-data examples/accuracy_cost_basilisk.json]
                                      [--only-openfoam] [--svg FILE] [--json FILE] [--work DIR]
                                      [--cells 10,5,2.5,1.5625,1.25,0.78] [--reference-threads N] [--quick]

Two problems, each code over its knobs (cell size; Courant number; largest time step):
  sheet     a sand sheet 10 mm thick, r in [0.8, 0.95] m, sliding on the no-slip base at U0 =
            0.5 m/s (DP; the exact u = U0 - a t until it stops at 0.085 s, a = mu g (1 + 0.0143),
            the base's friction of the sheet's weight and the air's above it and the sheet's own
            plastic work as it stretches): the error is the
            largest |u - (U0 - a t)| / U0 of the middle (r in [0.85, 0.90], sand-weighted) at
            t = 0.01, ..., 0.06 s. The case of tests/axisym/test_verification.cpp and
            tests/foam/test_openfoam.cpp (`collapse --case ring` with a 1 x 0.05 m domain): granvisc
            through bench_sliding_sheet (tests/bench), OpenFOAM through `granvisc collapse
            --openfoam` with the sheet's velocity added to setFieldsDict.
  collapse  the low cylinder, DP, to t = 0.5 s, on the 0.5 x 0.2 m domain: the error is the largest
            relative error of the radii where the final h(r) falls below 5, 10 and 20 mm
            ("contours"), against each code's own converged reference (its finest time-converged
            run; the references' agreement is printed).
Time is the CPU time (user + system, os.wait4) of the solver process, one thread (granvisc
--threads 1, Basilisk OMP_NUM_THREADS=1) and serial OpenFOAM (interFoam; blockMesh, setFields and
the plug-in's build are not counted). OpenFOAM's runs take up to ~20 min each: they are read from
--data (written by --rerun-openfoam, with the command, machine, date, commit and load average)
unless --rerun-openfoam is given. Basilisk (GPL, built outside granvisc: ../shared/basilisk-anchor)
is read from --basilisk-data, the runs of tests/bench/basilisk_side_by_side.py --threads 1 with
the command that made them. granvisc's runs are made every time (about 15 min CPU, and its 0.78 mm
reference 20-45 min more, which --reference-threads 2 shortens: its time is not on the front;
--cells limits them, --quick runs 10 and 5 mm only), or read from an earlier --json with
--granvisc-runs.
Prints Markdown tables on stdout (progress on stderr) and writes the SVG of the codes' fronts
(error against CPU time, log-log). Needs python3 (standard library only), a built granvisc and
bench_sliding_sheet (`cmake --build build --target bench_sliding_sheet`), and OpenFOAM for
--rerun-openfoam (tests/foam/install-openfoam.sh).
"""
import argparse
import datetime
import html
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from granvisc_examples import (HERE, REPO, fail, find_granvisc, install_plugin, log, machine,  # noqa: E402
                               openfoam_env, profile, read_internal_field, read_vector_x, run_granvisc,
                               runout_radius, time_dirs)

H0 = 0.1                                  # the low cylinder's height [m]
LEVELS = [0.005, 0.01, 0.02]              # the body's contours [m]
SHEET_U0 = 0.5                            # the sheet's initial speed [m/s]
SHEET_H, SHEET_TOP = 0.01, 0.05           # the sheet's thickness and the domain's height [m]
SHEET_RHO, SHEET_RHO_AIR = 1430.0, 1.0    # the sand's and the air's density [kg/m^3]
SHEET_TIMES = [0.01, 0.02, 0.03, 0.04, 0.05, 0.06]
SHEET_CASE = ["--case", "ring", "--h0", "0.01", "--r0", "0.15", "--r-inner", "0.8", "--domain-r", "1.0",
              "--domain-z", "0.05", "--t-end", "0.06", "--write-times", "0.01,0.02,0.03,0.04,0.05"]
MM = {10: 0.01, 5: 0.005, 2.5: 0.0025, 1.67: 1.0 / 600, 1.5625: 1.5625e-3, 1.25: 0.00125,
      0.78: 7.8125e-4}  # cell sizes [m] by their mm label (1.5625 and 0.78: Basilisk's levels 7 and 8)

# The runs (cell label in mm, max Courant, max dt [s]); the reference of each code is marked.
# granvisc: its defaults (Courant 0.5, dt <= 5 ms, BDF2) and Courant 0.25 with dt <= 1 ms on every mesh, dt <= 2e-4 s
# on the coarse ones; the reference is the finest mesh at Courant 0.25 and dt <= 2e-4 s (within 0.4% of Courant
# 0.125 and 1e-4 s at 1.5625 mm, lib/axisym/README.md).
GV_COLLAPSE = [(c, co, dt) for c in (10, 5, 2.5, 1.5625, 1.25) for co, dt in ((0.5, 5e-3), (0.25, 1e-3))] + \
    [(c, 0.25, 2e-4) for c in (10, 5, 2.5)] + [(0.78, 0.5, 5e-3)]
GV_COLLAPSE_REF = (0.78, 0.25, 2e-4)
# OpenFOAM's runs, in the order made (cheap first): ("collapse", cell, Co, dt) or ("sheet", cell, Co, dt, stepping)
_C = [(10, 1.0, 5e-3), (10, 0.5, 1e-3), (10, 0.5, 2e-4), (5, 1.0, 5e-3), (5, 0.5, 1e-3), (5, 0.5, 2e-4),
      (2.5, 1.0, 5e-3), (2.5, 0.5, 1e-3), (1.67, 1.0, 5e-3)]
_S = [(c, co, dt, "courant") for c in (10, 5, 2.5, 1.67) for co, dt in ((1.0, 5e-3), (0.5, 1e-3), (0.5, 2e-4))] + \
     [(c, 0.5, 5e-5, "courant") for c in (10, 5, 2.5)] + [(10, 1.0, 5e-3, "viscous-limit"), (5, 1.0, 5e-3, "viscous-limit")]
OF_JOBS = [("collapse",) + x for x in _C] + [("sheet",) + x for x in _S] + \
          [("collapse", 2.5, 0.5, 2e-4), ("collapse", 1.67, 0.5, 1e-3), ("sheet", 1.67, 0.5, 5e-5, "courant"),
           ("collapse", 1.67, 0.5, 2e-4)]
GV_SHEET = [(c, co, dt) for c in (10, 5, 2.5, 1.67, 1.25) for co, dt in ((0.5, 5e-3), (0.25, 1e-3), (0.25, 2e-4))] + \
    [(c, 0.25, 5e-5) for c in (10, 5, 2.5)]
CODES = ("granvisc", "basilisk", "openfoam")
NAMES = {"granvisc": "granvisc", "basilisk": "Basilisk", "openfoam": "OpenFOAM (serial)"}
ERRORS = (0.02, 0.01, 0.005, 0.003)       # the errors at which the fronts are compared
BASILISK_BUILD = ("../shared/basilisk-anchor/collapse.c with -DCFLV/-DDTV setting CFL in event init and DT in main: "
                  "qcc -O2 -fopenmp -DCONSERVING=1 -DRECT=1 -DLEVEL=L [-DCFLV=c -DDTV=d]")


def key(x):
    """(problem, cell, Co, dt, stepping) of a job tuple or a run's record."""
    if isinstance(x, dict):
        return (x["problem"], x["cell_mm"], x["max_courant"], x["max_dt"], x.get("time_stepping", "courant"))
    return tuple(x) + (() if len(x) == 5 else ("courant",))


def run_cpu(cmd, cwd=None, env=None, stdout_path=None):
    """Run cmd, wait for it with os.wait4: (exit code, CPU seconds user + system, wall seconds, stdout)."""
    import time
    out = open(stdout_path, "w+") if stdout_path else tempfile.TemporaryFile("w+")
    err = tempfile.TemporaryFile("w+")
    t0 = time.monotonic()
    p = subprocess.Popen(cmd, cwd=cwd, env=env, stdout=out, stderr=err, text=True)
    _, status, ru = os.wait4(p.pid, 0)
    p.returncode = os.waitstatus_to_exitcode(status)
    wall = time.monotonic() - t0
    out.seek(0)
    err.seek(0)
    text, etext = out.read(), err.read()
    out.close()
    err.close()
    if p.returncode != 0:
        fail("%s failed (exit %d): %s" % (" ".join(cmd), p.returncode, etext.strip()[-2000:]))
    return ru.ru_utime + ru.ru_stime, wall, text


def sheet_deceleration():
    """The sheet's exact deceleration [m/s^2]: the base's Coulomb friction mu p of the sheet's
    weight and of the air's above it up to the open top (p = 0 there), q = rho_a (H - h) / (rho_s h)
    of the weight, and the sheet's own plastic work as it stretches at u/r (r = 0.875 m, the
    middle): mu g ((1 + q) + (h/r) (1 + 2 q)), 1.43% above mu g (DP, phi = 36.5 deg, g = 9.81;
    tests/axisym/helpers.hpp, sliding_deceleration)."""
    q = SHEET_RHO_AIR * (SHEET_TOP - SHEET_H) / (SHEET_RHO * SHEET_H)
    return math.sin(math.radians(36.5)) * 9.81 * ((1 + q) + SHEET_H / 0.875 * (1 + 2 * q))


def sheet_error(times_u):
    """Largest |u - (U0 - a t)| / U0 over (t, u) pairs, a the exact deceleration."""
    a = sheet_deceleration()
    return max(abs(u - max(0.0, SHEET_U0 - a * t)) for t, u in times_u) / SHEET_U0


# ---------------------------------------------------------------- OpenFOAM
class Foam:
    def __init__(self, exe, work):
        self.exe, self.work, self.plugin = exe, work, None
        self.env = openfoam_env()

    def write(self, name, args):
        d = os.path.join(self.work, name)
        fo = run_granvisc(self.exe, ["collapse"] + args + ["--openfoam", d, "--force", "--json"])
        lib = install_plugin(d, self.env, self.plugin)
        if not self.plugin:  # built once, kept beside the cases (which are removed)
            self.plugin = os.path.join(self.work, "libgranularViscosity.so")
            shutil.copy(lib, self.plugin)
        return d, fo

    def mesh(self, d):
        for step in ("blockMesh", "setFields"):
            with open(os.path.join(d, "log." + step), "w") as logf:
                if subprocess.run([step], cwd=d, env=self.env, stdout=logf, stderr=subprocess.STDOUT).returncode:
                    fail("%s failed, see %s/log.%s" % (step, d, step))

    def solve(self, d):
        cpu, wall, _ = run_cpu(["interFoam"], cwd=d, env=self.env, stdout_path=os.path.join(d, "log.interFoam"))
        with open(os.path.join(d, "log.interFoam")) as f:
            steps = sum(1 for line in f if line.startswith("Time = "))
        return cpu, wall, steps

    def collapse(self, cell, co, dt):
        name = "collapse-%g-%g-%g" % (cell, co, dt)
        d, fo = self.write(name, ["--case", "cylinder-low", "--openfoam-model", "dp", "--cell", repr(MM[cell]),
                                  "--max-courant", repr(co), "--max-dt", repr(dt), "--t-end", "0.5",
                                  "--write-times", "0.5", "--openfoam-time-step", "courant"])
        self.mesh(d)
        cpu, wall, steps = self.solve(d)
        written = time_dirs(d)
        last = written[max(written)]
        if abs(max(written) - 0.5) > 1e-9:
            fail("OpenFOAM stopped at t = %s in %s" % (last, d))
        h = profile(read_internal_field(os.path.join(d, last, "alpha.sand")), fo["cells_r"], fo["cells_z"], MM[cell])
        shutil.rmtree(d, ignore_errors=True)
        return {"code": "openfoam", "problem": "collapse", "cell_mm": cell, "max_courant": co, "max_dt": dt,
                "time_stepping": "courant", "cpu_s": cpu, "wall_s": wall, "steps": steps,
                "contours": [runout_radius(h, MM[cell], x) for x in LEVELS],
                "runout": runout_radius(h, MM[cell], 0.001)}

    def sheet(self, cell, co, dt, ts):
        name = "sheet-%g-%g-%g-%s" % (cell, co, dt, ts)
        d, fo = self.write(name, SHEET_CASE + ["--openfoam-model", "dp", "--cell", repr(MM[cell]), "--max-courant",
                                               repr(co), "--max-dt", repr(dt), "--openfoam-time-step", ts])
        path = os.path.join(d, "system", "setFieldsDict")
        with open(path) as f:
            text = f.read()
        end = text.rfind(");")  # the end of the regions list, as tests/foam/test_openfoam.cpp does
        text = text[:end] + ("    boxToCell\n    {\n        box (0.8 -1 0) (0.95 1 0.01);\n"
                             "        fieldValues ( volVectorFieldValue U (%r 0 0) );\n    }\n" % SHEET_U0) + text[end:]
        with open(path, "w") as f:
            f.write(text)
        self.mesh(d)
        cpu, wall, steps = self.solve(d)
        nr = fo["cells_r"]
        pairs = []
        for t, name_t in sorted(time_dirs(d).items()):
            if t <= 0:
                continue
            a = read_internal_field(os.path.join(d, name_t, "alpha.sand"))
            u = read_vector_x(os.path.join(d, name_t, "U"))
            su = sa = 0.0
            for k, ak in enumerate(a):
                r = (k % nr + 0.5) * MM[cell]
                if 0.85 < r < 0.90:
                    su += ak * r * u[k]
                    sa += ak * r
            pairs.append((t, su / sa))
        if len(pairs) != len(SHEET_TIMES):
            fail("OpenFOAM's sheet in %s wrote %d times, expected %d" % (d, len(pairs),
                                                                                          len(SHEET_TIMES)))
        shutil.rmtree(d, ignore_errors=True)
        return {"code": "openfoam", "problem": "sheet", "cell_mm": cell, "max_courant": co, "max_dt": dt,
                "time_stepping": ts, "cpu_s": cpu, "wall_s": wall, "steps": steps,
                "u": [[t, u] for t, u in pairs], "error": sheet_error(pairs)}


# ---------------------------------------------------------------- granvisc
def gv_collapse(exe, cell, co, dt, threads=1):
    cpu, wall, out = run_cpu([exe, "collapse", "--case", "cylinder-low", "--run", "--models", "dp", "--cell",
                              repr(MM[cell]), "--max-courant", repr(co), "--max-dt", repr(dt), "--t-end", "0.5",
                              "--write-times", "0.5", "--diagnostics", "none", "--threads", str(threads),
                              "--contour-levels", ",".join(repr(x / H0) for x in LEVELS), "--json"])
    r = json.loads(out)["runs"][0]
    if r["status"] != "completed":
        fail("granvisc's collapse at %g mm: %s" % (cell, r["status"]))
    return {"code": "granvisc", "problem": "collapse", "cell_mm": cell, "max_courant": co, "max_dt": dt,
            "threads": threads, "cpu_s": cpu, "wall_s": wall, "steps": r["steps"],
            "contours": [c["r"] for c in r["contours"]], "runout": r["runout"]}


def gv_sheet(driver, cell, co, dt):
    cpu, wall, out = run_cpu([driver, "--cell", repr(MM[cell]), "--max-courant", repr(co), "--max-dt", repr(dt),
                              "--threads", "1"])
    d = json.loads(out)
    pairs = [(s["t"], s["u"]) for s in d["samples"]]
    return {"code": "granvisc", "problem": "sheet", "cell_mm": cell, "max_courant": co, "max_dt": dt, "cpu_s": cpu,
            "wall_s": wall, "steps": d["steps"], "u": [[t, u] for t, u in pairs], "error": sheet_error(pairs)}


# ---------------------------------------------------------------- analysis
def commit():
    try:
        return subprocess.run(["git", "-C", REPO, "rev-parse", "--short", "HEAD"], stdout=subprocess.PIPE,
                              stderr=subprocess.DEVNULL, text=True).stdout.strip()
    except OSError:
        return ""


def basilisk_runs(record):
    """The collapse runs of a tests/bench/basilisk_side_by_side.py --json record (one thread), in this script's
    form: the cell from the number of cells on the 0.5 x 0.2 m domain, CFL and DT from the label ("..., CFL 0.4,
    DT 2e-4", or "defaults (CFL 0.8, DT 1e-2)")."""
    out = []
    for r in record["runs"]:
        if r["code"] != "basilisk" or r["threads"] != 1:
            continue
        m = re.search(r"CFL ([0-9.]+), DT ([0-9.e+-]+)", r["label"])
        if not m:
            fail("%s: Basilisk's run '%s' names no 'CFL x, DT y'" % (record["command"], r["label"]))
        out.append({"code": "basilisk", "problem": "collapse", "cell_mm": 1e3 * math.sqrt(0.5 * 0.2 / r["cells"]),
                    "max_courant": float(m.group(1)), "max_dt": float(m.group(2)), "cpu_s": r["cpu_s"],
                    "wall_s": r["wall_s"], "steps": r["steps"], "contours": r["contours"], "runout": r["runout"]})
    if not out:
        fail("%s: no one-thread Basilisk run" % record["command"])
    return out


def collapse_errors(runs, ref):
    for r in runs:
        r["contour_errors"] = [x / y - 1 for x, y in zip(r["contours"], ref["contours"])]
        r["error"] = max(abs(e) for e in r["contour_errors"])


def spatial_convergence(runs):
    """Each mesh's finest time setting (the least max_dt, then Courant number), coarse to fine, and each one's
    change of the 5, 10, 20 mm contours against the next coarser mesh: how far the code's own reference is
    from its mesh limit. The last change is a lower bound of the reference's spatial error unless the
    changes shrink by a steady factor (the refinement ratios here are 1.25-2)."""
    by_cell = {}
    for r in runs:
        c = round(r["cell_mm"], 3)
        if c not in by_cell or (r["max_dt"], r["max_courant"]) < (by_cell[c]["max_dt"], by_cell[c]["max_courant"]):
            by_cell[c] = r
    seq = [by_cell[c] for c in sorted(by_cell, reverse=True)]
    return [(b, [100 * (x / y - 1) for x, y in zip(b["contours"], a["contours"])]) for a, b in zip(seq, seq[1:])]


def front(runs):
    """The runs no other run beats in both error and CPU time, by CPU time."""
    pts = sorted(runs, key=lambda r: (r["cpu_s"], r["error"]))
    out, best = [], float("inf")
    for r in pts:
        if r["error"] < best:
            out.append(r)
            best = r["error"]
    return out


def time_for(runs, target):
    """Least CPU time of a run within target, else the front's log-log interpolation (None if out of reach)."""
    f = front([r for r in runs if r["error"] > 0])
    hit = [r["cpu_s"] for r in f if r["error"] <= target]
    if not hit:
        return None, None
    t_hit = min(hit)
    for a, b in zip(f, f[1:]):
        if a["error"] > target >= b["error"]:
            s = (math.log(target) - math.log(a["error"])) / (math.log(b["error"]) - math.log(a["error"]))
            return t_hit, math.exp(math.log(a["cpu_s"]) + s * (math.log(b["cpu_s"]) - math.log(a["cpu_s"])))
    return t_hit, t_hit


def label(r):
    s = "%g mm, %s %g, dt <= %g s" % (r["cell_mm"], "CFL" if r["code"] == "basilisk" else "Co", r["max_courant"],
                                      r["max_dt"])
    if r.get("threads", 1) > 1:
        s += " (%d threads)" % r["threads"]
    if r.get("time_stepping") == "viscous-limit":
        s = "%g mm, viscous-limit (momentum predictor, dt <= 0.5 cell^2/nu_max)" % r["cell_mm"]
    return s


def svg(problems, path):
    """Two panels (sheet, collapse), error [%] against CPU time [s], log-log, both codes' runs and fronts."""
    W, H, ml, mr, mt, mb = 940, 420, 70, 20, 50, 60
    pw = (W - ml - mr - 60) / 2
    colours = {"granvisc": "#1f77b4", "basilisk": "#2ca02c", "openfoam": "#d62728"}
    parts = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" font-family="sans-serif" '
             'font-size="12">' % (W, H), '<rect width="100%" height="100%" fill="white"/>']
    for k, (title, runs) in enumerate(problems):
        x0 = ml + k * (pw + 60)
        ph = H - mt - mb
        pos = [r for r in runs if r["error"] > 0]
        lx = [math.log10(r["cpu_s"]) for r in pos]
        ly = [math.log10(100 * r["error"]) for r in pos]
        ax0, ax1 = math.floor(min(lx)), math.ceil(max(lx))
        ay0, ay1 = math.floor(min(ly)), math.ceil(max(ly))

        def X(v):
            return x0 + (math.log10(v) - ax0) / (ax1 - ax0) * pw

        def Y(v):
            return mt + ph - (math.log10(100 * v) - ay0) / (ay1 - ay0) * ph
        parts.append('<text x="%.1f" y="%d" text-anchor="middle" font-size="14">%s</text>' % (x0 + pw / 2, mt - 25,
                                                                                          title))
        parts.append('<rect x="%.1f" y="%d" width="%.1f" height="%d" fill="none" stroke="black"/>' % (x0, mt, pw, ph))
        for e in range(ax0, ax1 + 1):
            x = x0 + (e - ax0) / (ax1 - ax0) * pw
            parts.append('<line x1="%.1f" y1="%d" x2="%.1f" y2="%d" stroke="#ddd"/>' % (x, mt, x, mt + ph))
            parts.append('<text x="%.1f" y="%d" text-anchor="middle">%g</text>' % (x, mt + ph + 16, 10.0 ** e))
        for e in range(ay0, ay1 + 1):
            y = mt + ph - (e - ay0) / (ay1 - ay0) * ph
            parts.append('<line x1="%.1f" y1="%.1f" x2="%.1f" y2="%.1f" stroke="#ddd"/>' % (x0, y, x0 + pw, y))
            parts.append('<text x="%.1f" y="%.1f" text-anchor="end">%g</text>' % (x0 - 5, y + 4, 10.0 ** e))
        if ay0 <= 0 <= ay1:  # the 1% line
            y = mt + ph - (0 - ay0) / (ay1 - ay0) * ph
            parts.append('<line x1="%.1f" y1="%.1f" x2="%.1f" y2="%.1f" stroke="#888" stroke-dasharray="4,3"/>'
                         % (x0, y, x0 + pw, y))
            parts.append('<text x="%.1f" y="%.1f" text-anchor="end" fill="#666">1%%</text>' % (x0 + pw - 4, y - 4))
        parts.append('<text x="%.1f" y="%d" text-anchor="middle">CPU time, one core [s]</text>' % (x0 + pw / 2,
                                                                                                 H - 18))
        parts.append('<text transform="translate(%.1f %.1f) rotate(-90)" text-anchor="middle">error [%%]</text>'
                     % (x0 - 45, mt + ph / 2))
        present = [c for c in CODES if any(r["code"] == c for r in pos)]
        for code in present:
            mine = [r for r in pos if r["code"] == code]
            for r in mine:
                parts.append('<circle cx="%.1f" cy="%.1f" r="3.5" fill="none" stroke="%s"><title>%s: %s, %.3g%%, '
                             '%.3g s</title></circle>' % (X(r["cpu_s"]), Y(r["error"]), colours[code], code,
                                                          html.escape(label(r)), 100 * r["error"], r["cpu_s"]))
            f = front(mine)
            if f:
                parts.append('<polyline fill="none" stroke="%s" stroke-width="2" points="%s"/>' % (
                    colours[code], " ".join("%.1f,%.1f" % (X(r["cpu_s"]), Y(r["error"])) for r in f)))
        for i, code in enumerate(present):
            ly_ = mt + 16 + 16 * i
            parts.append('<line x1="%.1f" y1="%d" x2="%.1f" y2="%d" stroke="%s" stroke-width="2"/>' % (
                x0 + pw - 150, ly_ - 4, x0 + pw - 125, ly_ - 4, colours[code]))
            parts.append('<text x="%.1f" y="%d">%s</text>' % (x0 + pw - 120, ly_, NAMES[code]))
    parts.append("</svg>")
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write("\n".join(parts) + "\n")
    os.replace(tmp, path)


def table(runs, kind):
    if kind == "sheet":
        print("| code | run | steps | CPU [s] | largest error of u [% of U0] |")
        print("|---|---|---:|---:|---:|")
        for r in sorted(runs, key=lambda r: (r["code"], -r["cell_mm"], r["cpu_s"])):
            print("| %s | %s | %d | %.3g | %.3g |" % (r["code"], label(r), r["steps"], r["cpu_s"], 100 * r["error"]))
    else:
        print("| code | run | steps | CPU [s] | 5, 10, 20 mm contours [m] | their errors [%] | largest [%] |")
        print("|---|---|---:|---:|---|---|---:|")
        for r in sorted(runs, key=lambda r: (r["code"], -r["cell_mm"], r["cpu_s"])):
            print("| %s | %s%s | %d | %.3g | %s | %s | %.2f |" % (
                r["code"], label(r), " (reference)" if r.get("reference") else "", r["steps"], r["cpu_s"],
                ", ".join("%.4f" % x for x in r["contours"]),
                ", ".join("%+.2f" % (100 * e) for e in r["contour_errors"]), 100 * r["error"]))
    print()


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--granvisc", default=os.path.join(REPO, "build", "app", "granvisc"))
    ap.add_argument("--sheet-driver", default=os.path.join(REPO, "build", "tests", "bench", "bench_sliding_sheet"))
    ap.add_argument("--data", default=os.path.join(HERE, "accuracy_cost_openfoam.json"),
                    help="OpenFOAM's runs (read; written with --rerun-openfoam)")
    ap.add_argument("--basilisk-data", default=os.path.join(HERE, "accuracy_cost_basilisk.json"),
                    help="Basilisk's runs (tests/bench/basilisk_side_by_side.py --threads 1, with its command)")
    ap.add_argument("--reference-threads", type=int, default=1, help="threads of granvisc's reference run (its "
                    "CPU time is not on the front; the result does not depend on the thread count)")
    ap.add_argument("--rerun-openfoam", action="store_true", help="run OpenFOAM's cases again (hours) into --data")
    ap.add_argument("--resume", action="store_true", help="with --rerun-openfoam: keep the runs in --data, "
                    "make the missing ones")
    ap.add_argument("--granvisc-runs", help="read granvisc's runs from this file (an earlier --json) instead of "
                    "running them")
    ap.add_argument("--only-openfoam", action="store_true", help="with --rerun-openfoam: OpenFOAM's runs only")
    ap.add_argument("--cells", default="10,5,2.5,1.5625,1.25,0.78", help="granvisc's cell sizes [mm], of "
                    "10,5,2.5,1.5625,1.25,0.78")
    ap.add_argument("--quick", action="store_true", help="granvisc at 10 and 5 mm only (--cells 10,5), the "
                    "reference at 5 mm")
    ap.add_argument("--svg", default=os.path.join(REPO, "build", "accuracy_cost.svg"))
    ap.add_argument("--json", help="also write every run as one JSON document here")
    ap.add_argument("--work", help="folder for the OpenFOAM cases (default: a temporary one, removed)")
    a = ap.parse_args()
    try:
        cells = [float(x) for x in a.cells.split(",")]
    except ValueError:
        fail("--cells '%s': expected comma-separated cell sizes in mm" % a.cells)
    if any(c not in MM for c in cells):
        fail("--cells '%s': expected sizes among %s mm" % (a.cells, ",".join("%g" % c for c in MM)))
    if a.quick:
        cells = [10, 5]
    exe = find_granvisc(a.granvisc)

    if a.rerun_openfoam:
        work = a.work or tempfile.mkdtemp(prefix="granvisc-accuracy-cost-")
        os.makedirs(work, exist_ok=True)
        foam = Foam(exe, work)
        data = {"command": "python3 examples/accuracy_cost.py --rerun-openfoam" +
                (" --only-openfoam" if a.only_openfoam else ""),
                "commit": commit(), "date": datetime.datetime.utcnow().strftime("%Y-%m-%d %H:%M UTC"),
                "machine": machine(), "load_average_start": list(os.getloadavg()),
                "solver": "interFoam (OpenFOAM v1912), serial, --openfoam-time-step as given", "runs": []}
        if a.resume and os.path.exists(a.data):
            with open(a.data) as f:
                data = json.load(f)
            data.setdefault("resumed", []).append({"commit": commit(), "date": datetime.datetime.utcnow().strftime(
                "%Y-%m-%d %H:%M UTC"), "load_average_start": list(os.getloadavg())})

        def save():
            (data["resumed"][-1] if data.get("resumed") else data)["load_average_end"] = list(os.getloadavg())
            tmp = a.data + ".tmp"
            with open(tmp, "w") as f:
                json.dump(data, f, indent=1)
                f.write("\n")
            os.replace(tmp, a.data)
        done = set(key(r) for r in data["runs"])
        for job in OF_JOBS:
            if key(job) in done:
                continue
            log("OpenFOAM %s, %g mm, Co %g, dt %g %s" % (job[0], job[1], job[2], job[3], " ".join(job[4:])))
            data["runs"].append(foam.collapse(*job[1:]) if job[0] == "collapse" else foam.sheet(*job[1:]))
            log("  %.1f s CPU, %.1f s wall, %d steps" % (data["runs"][-1]["cpu_s"], data["runs"][-1]["wall_s"],
                                                       data["runs"][-1]["steps"]))
            save()
        if not a.work:
            shutil.rmtree(work, ignore_errors=True)
        if a.only_openfoam:
            return
    with open(a.data) as f:
        data = json.load(f)
    of_runs = data["runs"] + data.get("recorded", [])  # recorded: runs kept from an earlier commit, with a note
    of_collapse = [r for r in of_runs if r["problem"] == "collapse"]
    refs = [r for r in of_collapse if r.get("reference")]
    of_ref = refs[0] if refs else min(of_collapse, key=lambda r: (r["cell_mm"], r["max_dt"], r["max_courant"]))
    of_ref["reference"] = True
    of_collapse = [r for r in of_collapse if r is not of_ref]
    if a.granvisc_runs:
        with open(a.granvisc_runs) as f:
            saved = json.load(f)
        gv_runs, gv_runs_meta = saved["granvisc"], saved["granvisc_made"]
        gv_ref = [r for r in gv_runs if r.get("reference")][0]
    else:
        driver = a.sheet_driver
        if not os.path.exists(driver):
            fail("%s not found (cmake --build build --target bench_sliding_sheet, or pass "
                     "--sheet-driver)" % driver)
        gv_runs, gv_load = [], list(os.getloadavg())
        gv_commit, gv_start = commit(), datetime.datetime.utcnow().strftime("%Y-%m-%d %H:%M")  # the runs' own
        for cell, co, dt in GV_SHEET:
            if cell in cells:
                log("granvisc sheet, %g mm, Co %g, dt %g" % (cell, co, dt))
                gv_runs.append(gv_sheet(driver, cell, co, dt))
        for cell, co, dt in GV_COLLAPSE + [GV_COLLAPSE_REF]:
            if cell in cells:
                log("granvisc collapse, %g mm, Co %g, dt %g" % (cell, co, dt))
                threads = a.reference_threads if (cell, co, dt) == GV_COLLAPSE_REF else 1
                gv_runs.append(gv_collapse(exe, cell, co, dt, threads))
                log("  %.1f s CPU, %d steps" % (gv_runs[-1]["cpu_s"], gv_runs[-1]["steps"]))
        # the reference: GV_COLLAPSE_REF, or the finest run made when --cells leaves it out
        gv_ref = min((r for r in gv_runs if r["problem"] == "collapse"),
                     key=lambda r: (r["cell_mm"], r["max_dt"], r["max_courant"]))
        gv_ref["reference"] = True
        gv_runs_meta = {"commit": gv_commit, "date": gv_start + "-" + datetime.datetime.utcnow().strftime("%H:%M UTC"),
                        "load_average_start": gv_load, "load_average_end": list(os.getloadavg())}
    gv_collapse_runs = [r for r in gv_runs if r["problem"] == "collapse" and r is not gv_ref]
    collapse_errors(gv_collapse_runs + [gv_ref], gv_ref)
    collapse_errors(of_collapse + [of_ref], of_ref)
    sheet = [r for r in gv_runs + of_runs if r["problem"] == "sheet"]
    for r in sheet:  # from the kept velocities, against today's exact solution
        r["error"] = sheet_error(r["u"])
    with open(a.basilisk_data) as f:
        bas = json.load(f)
    bas_runs = basilisk_runs(bas)
    bas_ref = min(bas_runs, key=lambda r: (r["cell_mm"], r["max_dt"], r["max_courant"]))
    bas_ref["reference"] = True
    bas_collapse = [r for r in bas_runs if r is not bas_ref]
    collapse_errors(bas_collapse + [bas_ref], bas_ref)
    collapse = gv_collapse_runs + bas_collapse + of_collapse
    refs = {"granvisc": gv_ref, "basilisk": bas_ref, "openfoam": of_ref}

    m = machine()
    of_end = (data["resumed"][-1] if data.get("resumed") else data)["load_average_end"]
    print("granvisc (one thread), Basilisk (OMP_NUM_THREADS=1) and serial OpenFOAM v1912 interFoam, CPU time "
          "(user + system) of the solver process; %s, %d cores. granvisc: commit %s, %s, load average %.1f to %.1f. "
          "Basilisk: `%s` (%s, load average %.1f to %.1f; %s). OpenFOAM: `%s` (commit %s, %s%s, load average %.1f "
          "to %.1f).\n" % (
              m["cpu"], m["cores"], gv_runs_meta["commit"], gv_runs_meta["date"],
              gv_runs_meta["load_average_start"][0], gv_runs_meta["load_average_end"][0], bas["command"],
              bas["date"], bas["load_average_start"][0], bas["load_average_end"][0], BASILISK_BUILD, data["command"],
              data["commit"], data["date"], "".join(", resumed %s" % x["date"] for x in data.get("resumed", [])),
              data["load_average_start"][0], of_end[0]))
    print("### The sliding sheet: largest |u - (U0 - a t)| / U0, a = mu g (1 + 0.0143), at t = 0.01-0.06 s\n")
    table(sheet, "sheet")
    print("### The low cylinder: the 5, 10, 20 mm contours against each code's reference\n")
    print("References: %s.%s The references against granvisc's: %s.\n" % (
        "; ".join("%s %s, %s m" % (NAMES[c], label(refs[c]), ", ".join("%.4f" % x for x in refs[c]["contours"]))
                  for c in CODES),
        " (OpenFOAM's: %s)" % of_ref["note"] if of_ref.get("note") else "",
        "; ".join("%s %s %%" % (NAMES[c], ", ".join("%+.2f" % (100 * (x / y - 1)) for x, y in
                                                      zip(refs[c]["contours"], gv_ref["contours"])))
                  for c in CODES if c != "granvisc")))
    table(collapse + list(refs.values()), "collapse")
    print("### How far each reference is from its mesh limit\n")
    print("Each mesh's finest time setting against the next coarser mesh's (the change of the 5, 10, 20 mm "
          "contours when the cells shrink; the last row is the reference's own change):\n")
    print("| code | mesh (finest time setting) | change of the 5, 10, 20 mm contours [%] | largest [%] |")
    print("|---|---|---|---:|")
    floor = {}
    for code in CODES:
        steps = spatial_convergence([r for r in collapse + list(refs.values()) if r["code"] == code])
        for r, d in steps:
            print("| %s | %s | %s | %.2f |" % (code, label(r), ", ".join("%+.2f" % x for x in d),
                                              max(abs(x) for x in d)))
        if steps:
            floor[code] = max(abs(x) for x in steps[-1][1])
    print()
    print("The last refinement moved each reference's largest contour by %s. The changes do not shrink from "
          "mesh to mesh, so no reference is closer to its mesh limit than about that, and errors below it are not "
          "measured by these references.\n" % ", ".join(
              "%.2f%% (%s)" % (floor[c], NAMES[c]) for c in CODES if c in floor))
    print("### CPU time for a given error (the least of the runs within it; in brackets the front's log-log "
          "interpolation)\n")
    print("| problem, error | granvisc | Basilisk | OpenFOAM | Basilisk / granvisc |")
    print("|---|---:|---:|---:|---:|")
    for name, runs, errors in (("sliding sheet", sheet, (0.01,)), ("low cylinder, contours", collapse, ERRORS)):
        for e in errors:
            cols, hit = [], {}
            for code in CODES:
                mine = [r for r in runs if r["code"] == code]
                t, ti = time_for(mine, e)
                hit[code] = t
                cols.append("-" if not mine else "not reached" if t is None else "%.3g s (%.3g s)" % (t, ti))
            ratio = "%.2f" % (hit["basilisk"] / hit["granvisc"]) if hit["basilisk"] and hit["granvisc"] else "-"
            print("| %s, %g%% | %s | %s |" % (name, 100 * e, " | ".join(cols), ratio))
    print()
    svg([("The sliding sheet: error of u", sheet), ("The low cylinder: error of the 5, 10, 20 mm contours",
                                                     collapse)], a.svg)
    log("wrote " + a.svg)
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"granvisc": gv_runs, "granvisc_made": gv_runs_meta, "basilisk": bas["runs"],
                       "openfoam": of_runs}, f, indent=1)


if __name__ == "__main__":
    main()
