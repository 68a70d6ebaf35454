#!/usr/bin/env python3
"""The paper's collapse question asked again with mu(I) (issue 34): does the yield surface (DP,
MC, MN) change the deposit when the friction follows the inertial number?

For the presets cylinder-low (a = 1/2), ring and cylinder-tall (a = 2), each on two meshes, the
three surfaces under constant friction (mu = sin 36.5 deg, the paper's) and under Jop et al.'s
mu(I) and Barker & Gray's regularised mu(I) at each grain diameter d, with the parameters of
lib/axisym/README.md ("With mu(I)"): mu_s = sin 36.5 deg, Jop et al.'s mu_2 - mu_s and I_0, the
regularised law's mu_d shifted by the same mu_s, rho_s = 2650 kg/m^3 (quartz). Then the aspect
sweeps with each mu(I) law (--sweep-laws) at one d. Prints Markdown tables: the 5/10/20 mm contours; MC and MN against DP
(the body: the largest contour change); mu(I) against constant friction; against Lube et al.'s
runout law; the mesh dependence; the shares of the sand where the law is ill-posed (the
`well_posedness` diagnostic at t = 0.1 s, while the sand flows, and at the end); the cost; a
run that fails (a blow-up) is listed, and the study goes on.

Runs the built binary with --json (python3 standard library only); each granvisc process runs
the three surfaces of one (case, mesh, law, d) on one thread.

Usage: python3 examples/collapse_mu_i.py [--granvisc build/app/granvisc] [--d 1e-4,5e-4,2e-3]
       [--cells 0.01,0.005] [--cases cylinder-low,ring,cylinder-tall] [--parallel]
       [--sweep-d 5e-4] [--sweep-cells 10] [--sweep-laws mu_i,mu_i_regularised] [--no-sweep]
       [--sweep-only] [--save results.json] [--quick]
  --parallel  two granvisc processes at a time (the machine's 2 cores), one thread each
  --quick     the low cylinder at 10 mm, d = 0.5 mm, no sweep (a few seconds; the smoke test)
"""
import argparse
import json
import math
import os
import resource
import sys
import time
from concurrent.futures import ThreadPoolExecutor

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from granvisc_examples import find_granvisc, log, machine, run_granvisc  # noqa: E402

MU_S = math.sin(math.radians(36.5))  # the paper's friction as the quasi-static mu_s
JOP = {"mu_s": 0.382, "mu_2": 0.643, "i_0": 0.279}  # Jop et al. (2006), glass beads
BG = {"mu_s": 0.382, "mu_d": 0.557, "mu_inf": 0.05}  # Barker & Gray (2017), granvisc's defaults
RHO_S = 2650.0  # quartz grains [kg/m^3]


def law_flags(law, d):
    """The friction flags of one law at grain diameter d [m]."""
    if law == "constant":
        return []
    common = ["--friction", law, "--mu-s", "%.6g" % MU_S, "--i-0", "%g" % JOP["i_0"], "--rho-s", "%g" % RHO_S,
              "--grain-diameter", "%g" % d]
    if law == "mu_i":
        return common + ["--mu-2", "%.6g" % (MU_S + JOP["mu_2"] - JOP["mu_s"])]
    return common + ["--mu-d", "%.6g" % (MU_S + BG["mu_d"] - BG["mu_s"]), "--mu-inf", "%g" % BG["mu_inf"]]


def collapse(exe, case, cell, law, d, failures):
    args = ["collapse", "--case", case, "--run", "--models", "dp,mc,mn", "--cell", "%g" % cell, "--threads", "1",
            "--diagnostics", "dissipation,well_posedness", "--write-times", "0.1"] + law_flags(law, d) + ["--json"]
    t0 = time.monotonic()
    doc = run_granvisc(exe, args, failures)  # a blow-up is a result: kept, and the study goes on
    log("%s %g mm %s%s: %.0f s wall" % (case, cell * 1e3, law, "" if law == "constant" else " d %g mm" % (d * 1e3),
                                        time.monotonic() - t0))
    return {"case": case, "cell": cell, "law": law, "d": None if law == "constant" else d, "doc": doc}


def sweep(exe, aspect, cells, law, d, workers):
    args = ["collapse", "--sweep-aspect", aspect, "--sweep-cells", str(cells), "--models", "dp,mc,mn",
            "--sweep-workers", str(workers), "--threads", "1"] + law_flags(law, d) + ["--json"]
    doc = run_granvisc(exe, args)
    return None if doc is None else {"law": law, "doc": doc}


def pct(x, f="{:+.2f}%"):
    return "-" if x is None else f.format(100 * x)


def body(run):
    """The largest |change| of the body's contours against DP (None for DP)."""
    dd = run.get("deposit_difference")
    if not dd:
        return None
    ch = [c["change"] for c in dd["contours"] if c["change"] is not None]
    return max(ch, key=abs) if ch else None


def contours(run):
    return [c["r"] for c in run["contours"]]


def label(r):
    return r["law"] if r["d"] is None else "%s, d = %g mm" % (r["law"], r["d"] * 1e3)


def shares(run, lab):
    for s in run["snapshots"]:
        if s["label"] == lab and "well_posedness" in s:
            return s["well_posedness"]
    return None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--granvisc", default="build/app/granvisc")
    ap.add_argument("--d", default="1e-4,5e-4,2e-3")
    ap.add_argument("--cells", default="0.01,0.005")
    ap.add_argument("--cases", default="cylinder-low,ring,cylinder-tall")
    ap.add_argument("--laws", default="constant,mu_i,mu_i_regularised")
    ap.add_argument("--parallel", action="store_true")
    ap.add_argument("--sweep-aspect", default="0.25,0.5,1,1.5,2,3,4")
    ap.add_argument("--sweep-d", type=float, default=5e-4)
    ap.add_argument("--sweep-laws", default="mu_i,mu_i_regularised")
    ap.add_argument("--sweep-cells", type=int, default=10)
    ap.add_argument("--no-sweep", action="store_true")
    ap.add_argument("--sweep-only", action="store_true", help="the aspect sweeps alone, no preset runs")
    ap.add_argument("--save", default="")
    ap.add_argument("--quick", action="store_true")
    o = ap.parse_args()
    if o.quick:
        o.d, o.cells, o.cases, o.no_sweep = "5e-4", "0.01", "cylinder-low", True
    exe = find_granvisc(o.granvisc)
    ds = [float(x) for x in o.d.split(",")]
    cells = [float(x) for x in o.cells.split(",")]
    cases = o.cases.split(",")
    jobs = [] if o.sweep_only else [(c, h, law, d) for c in cases for h in cells for law in o.laws.split(",")
                                    for d in (ds if law != "constant" else [None])]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.monotonic()
    with ThreadPoolExecutor(max_workers=2 if o.parallel else 1) as pool:
        failures = []
        res = [r for r in pool.map(lambda j: collapse(exe, *j, failures), jobs) if r["doc"] is not None]
    sweeps = [] if o.no_sweep else [
        sweep(exe, o.sweep_aspect, o.sweep_cells, law, o.sweep_d, 2 if o.parallel else 1)
        for law in o.sweep_laws.split(",")]
    sweeps = [w for w in sweeps if w is not None]
    wall = time.monotonic() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    if o.save:
        with open(o.save, "w") as f:
            json.dump({"runs": res, "sweeps": sweeps, "wall_s": wall, "cpu_s": cpu, "failures": failures}, f)

    def find(case, cell, law, d):
        for r in res:
            if r["case"] == case and r["cell"] == cell and r["law"] == law and r["d"] == d:
                return r
        return None

    def preset_tables():
        """The tables of the preset runs: the body, against constant friction and Lube et al., the
        mesh dependence, the ill-posed shares."""
        print("#### The deposit's body: where the final h falls below 5, 10, 20 mm [m]; MC and MN against DP\n")
        print("| case | cell | friction | DP contours | MC vs DP: runout; contours | MN vs DP: runout; contours "
              "| body: MC, MN |")
        print("|---|---|---|---|---|---|---|")
        for r in res:
            runs = r["doc"]["runs"]
            cols = []
            for run in runs[1:]:
                dd = run["deposit_difference"]
                cols.append("%s; %s" % (pct(dd["runout"]), ", ".join(pct(c["change"]) for c in dd["contours"])))
            print("| %s | %g mm | %s | %s | %s | %s, %s |" % (
                r["case"], r["cell"] * 1e3, label(r), ", ".join("%.4f" % x for x in contours(runs[0])), " | ".join(cols),
                pct(body(runs[1])), pct(body(runs[2]))))

        print("\n#### mu(I) against constant friction (same surface, same cell): the contours' change, "
              "and against Lube et al.'s runout law\n")
        print("| case | cell | friction | DP: contours vs constant | MN: contours vs constant | runout DP, MC, MN [m] "
              "| vs Lube (DP) |")
        print("|---|---|---|---|---|---|---|")
        for r in res:
            ref = find(r["case"], r["cell"], "constant", None)
            runs = r["doc"]["runs"]
            lube = r["doc"].get("lube_runout")
            vs = []
            for m in (0, 2):
                if ref is None:
                    vs.append("-")
                    continue
                vs.append(", ".join(pct(a / b - 1) for a, b in zip(contours(runs[m]), contours(ref["doc"]["runs"][m]))))
            lub = "-" if not lube else pct(runs[0]["runout"] / lube - 1)
            print("| %s | %g mm | %s | %s | %s | %s | %s |" % (
                r["case"], r["cell"] * 1e3, label(r), vs[0], vs[1], ", ".join("%.4f" % x["runout"] for x in runs), lub))

        if len(cells) > 1:
            print("\n#### Mesh dependence: the contours from %g to %g mm (DP; MC, MN: their body vs DP at each cell)\n"
                  % (cells[0] * 1e3, cells[1] * 1e3))
            print("| case | friction | DP contours' change | MN contours' change | body MC, MN at %g mm | at %g mm |"
                  % (cells[0] * 1e3, cells[1] * 1e3))
            print("|---|---|---|---|---|---|")
            for r in res:
                if r["cell"] != cells[0]:
                    continue
                f = find(r["case"], cells[1], r["law"], r["d"])
                if f is None:
                    continue
                a, b = r["doc"]["runs"], f["doc"]["runs"]
                ch = [", ".join(pct(y / x - 1) for x, y in zip(contours(a[m]), contours(b[m]))) for m in (0, 2)]
                print("| %s | %s | %s | %s | %s, %s | %s, %s |" % (r["case"], label(r), ch[0], ch[1], pct(body(a[1])),
                                                               pct(body(a[2])), pct(body(b[1])), pct(body(b[2]))))

        print("\n#### Where the law is ill-posed: shares of the sand cells (DP run) at t = 0.1 s and at the end\n")
        print("| case | cell | friction | I_1^N, I_2^N | t = 0.1 s: at rest; ill-posed (I < I_1^N, > I_2^N); median I "
              "| end: at rest; ill-posed |")
        print("|---|---|---|---|---|---|")
        for r in res:
            if r["law"] == "constant":
                continue
            run = r["doc"]["runs"][0]
            w1, we = shares(run, "t=0.1"), shares(run, "end")
            if w1 is None:
                continue

            def g(x, f="{:.3g}"):
                return "-" if x is None else f.format(x)

            print("| %s | %g mm | %s | %s, %s | %s; %s (%s, %s); %s | %s; %s |" % (
                r["case"], r["cell"] * 1e3, label(r), g(w1["i_1n"]), g(w1["i_2n"]), pct(w1["at_rest"], "{:.1f}%"),
                pct(w1["ill_posed"], "{:.1f}%"), pct(w1["ill_posed_low"], "{:.1f}%"), pct(w1["ill_posed_high"], "{:.1f}%"),
                g(w1["i_median"]), pct(we["at_rest"], "{:.1f}%") if we else "-",
                pct(we["ill_posed"], "{:.1f}%") if we else "-"))

    if res:
        preset_tables()

    for w in sweeps:
        sw = w["doc"]
        print("\n#### The aspect sweep with %s (d = %g mm, %d cells per min(h0, r0))\n" % (
            w["law"], o.sweep_d * 1e3, o.sweep_cells))
        print("| a | (r-r0)/r0 DP (vs Lube) | MC vs DP: runout; body | MN vs DP: runout; body |")
        print("|---|---|---|---|")
        for p in sw["points"]:
            runs = p["runs"]
            cols = ["%s; %s" % (pct(run["deposit_difference"]["runout"]), pct(body(run))) for run in runs[1:]]
            print("| %g | %.3f (%s) | %s |" % (p["a"], runs[0]["relative_runout"], pct(runs[0]["runout_vs_lube"]),
                                              " | ".join(cols)))
        print("\na_threshold %s (runout %s, body %s); auto agrees at %d of %d a" % (
            sw["a_threshold"], sw["a_threshold_runout"], sw["a_threshold_body"],
            sum(bool(p["auto"]["agrees"]) for p in sw["points"]), len(sw["points"])))

    if failures:
        print("\n#### Failed runs (not in the tables)\n")
        for m in failures:
            print("- " + m)
    load = os.getloadavg()
    print("\n%d collapse commands%s: %.0f s wall, %.0f s CPU; load average %.1f, %.1f, %.1f; %s" % (
        len(res), "" if not sweeps else " and %d aspect sweeps" % len(sweeps), wall, cpu, load[0], load[1], load[2],
        machine()["cpu"]))


if __name__ == "__main__":
    main()
