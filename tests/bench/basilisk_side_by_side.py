#!/usr/bin/env python3
"""granvisc and Basilisk on the same low cylinder, side by side in one session (tests/bench/README.md).

    tests/bench/basilisk_side_by_side.py --bench build/tests/bench/bench_collapse \\
        --basilisk LABEL=BINARY [--basilisk LABEL=BINARY ...] [--granvisc LABEL=CELL[:FLAGS] ...] \\
        [--threads 1,2] [--repeat 2] [--json FILE]

Basilisk is GPL: it is built outside granvisc (../shared/basilisk-anchor: its case collapse.c and
build.sh; `qcc -O2 -fopenmp -DCONSERVING=1 -DRECT=1 -DLEVEL=7 [-DCFLV=0.4 -DDTV=2e-4] collapse.c`),
and only its results are kept here, as data with this command. Each --basilisk binary is such a
build (OpenMP; OMP_NUM_THREADS sets its threads), run in a fresh temporary folder; each --granvisc
is a bench_collapse run at cell CELL [m] with the extra flags FLAGS (comma-separated, e.g.
`1.5625e-3:--courant,0.5`). The runs alternate: for each repetition, for each thread count, every
run once, so that a change of the machine's speed during the session touches all of them alike.
Prints a Markdown table per thread count (steps, best and range of the wall times, CPU, the 5, 10
and 20 mm contours) and, with --json, writes every run with the machine, date, commit and load.
Standard library only.
"""
import argparse
import datetime
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(HERE)), "examples"))
from granvisc_examples import REPO, fail, log, machine  # noqa: E402


def timed(cmd, cwd=None, env=None):
    """Run cmd to its end: (stdout, wall s, CPU s user + system of the process and its threads)."""
    out = tempfile.TemporaryFile("w+")
    t0 = time.monotonic()
    p = subprocess.Popen(cmd, cwd=cwd, env=env, stdout=out, stderr=subprocess.DEVNULL, text=True)
    _, status, ru = os.wait4(p.pid, 0)
    wall = time.monotonic() - t0
    if os.waitstatus_to_exitcode(status) != 0:
        fail("%s failed (exit %d)" % (" ".join(cmd), os.waitstatus_to_exitcode(status)))
    out.seek(0)
    text = out.read()
    out.close()
    return text, wall, ru.ru_utime + ru.ru_stime


def basilisk(binary, threads):
    """One run of a Basilisk build of collapse.c: steps, cells and the 1, 5, 10, 20 mm contours (out.txt)."""
    work = tempfile.mkdtemp(prefix="basilisk-")
    try:
        env = dict(os.environ, OMP_NUM_THREADS=str(threads))
        text, wall, cpu = timed([os.path.abspath(binary)], cwd=work, env=env)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    m = re.search(r"cells (\d+) steps (\d+)", text)
    contours = dict((float(a), float(b)) for a, b in re.findall(r"h < ([\d.]+) mm: .* interpolated r = ([\d.]+) m", text))
    if not m or not all(x in contours for x in (5.0, 10.0, 20.0)):
        fail("%s: no grid, steps or contours in its output" % binary)
    return {"cells": int(m.group(1)), "steps": int(m.group(2)), "wall_s": wall, "cpu_s": cpu,
            "contours": [contours[5.0], contours[10.0], contours[20.0]], "runout": contours.get(1.0)}


def granvisc(bench, cell, flags, threads):
    """One bench_collapse run: its table row's steps, cells and contours."""
    text, wall, cpu = timed([bench, cell, "--threads", str(threads)] + flags)
    rows = [line.split() for line in text.splitlines() if line.strip() and not line.startswith(("#", "cell_mm"))]
    if len(rows) != 1 or rows[0][-1] != "completed":
        fail("bench_collapse %s %s: no completed run in its output" % (cell, " ".join(flags)))
    f = rows[0]
    return {"cells": int(f[1]), "steps": int(f[2]), "wall_s": wall, "cpu_s": cpu,
            "contours": [float(x) for x in f[-2].split("/")], "runout": float(f[5])}


def commit():
    r = subprocess.run(["git", "-C", REPO, "rev-parse", "--short", "HEAD"], stdout=subprocess.PIPE,
                       stderr=subprocess.DEVNULL, text=True)
    return r.stdout.strip()


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--bench", default=os.path.join(REPO, "build", "tests", "bench", "bench_collapse"))
    ap.add_argument("--basilisk", action="append", default=[], metavar="LABEL=BINARY")
    ap.add_argument("--granvisc", action="append", default=[], metavar="LABEL=CELL[:FLAGS]")
    ap.add_argument("--threads", default="1,2")
    ap.add_argument("--repeat", type=int, default=2)
    ap.add_argument("--json")
    a = ap.parse_args()
    runs = []
    for spec in a.basilisk:
        label, _, binary = spec.partition("=")
        if not binary or not os.access(binary, os.X_OK):
            fail("--basilisk '%s': expected LABEL=BINARY, an executable Basilisk build" % spec)
        runs.append({"code": "basilisk", "label": label, "binary": binary})
    for spec in a.granvisc:
        label, _, rest = spec.partition("=")
        cell, _, flags = rest.partition(":")
        try:
            if not float(cell) > 0:
                raise ValueError
        except ValueError:
            fail("--granvisc '%s': expected LABEL=CELL[:FLAGS], CELL a size in m" % spec)
        runs.append({"code": "granvisc", "label": label, "cell": cell, "flags": [x for x in flags.split(",") if x]})
    if not runs:
        fail("nothing to run: give --basilisk and/or --granvisc")
    if any(r["code"] == "granvisc" for r in runs) and not os.access(a.bench, os.X_OK):
        fail("--bench %s: not an executable (cmake --build build --target bench_collapse)" % a.bench)
    try:
        threads = [int(x) for x in a.threads.split(",")]
    except ValueError:
        fail("--threads '%s': expected comma-separated thread counts" % a.threads)
    record = {"command": " ".join(sys.argv), "commit": commit(), "machine": machine(),
              "date": datetime.datetime.utcnow().strftime("%Y-%m-%d %H:%M UTC"),
              "load_average_start": list(os.getloadavg()), "runs": []}
    results = {}
    for rep in range(a.repeat):
        for t in threads:
            for r in runs:
                log("repetition %d, %d thread(s): %s %s" % (rep + 1, t, r["code"], r["label"]))
                res = basilisk(r["binary"], t) if r["code"] == "basilisk" else granvisc(a.bench, r["cell"], r["flags"], t)
                res.update(code=r["code"], label=r["label"], threads=t, repetition=rep + 1)
                record["runs"].append(res)
                results.setdefault((r["label"], t), []).append(res)
    record["load_average_end"] = list(os.getloadavg())
    for t in threads:
        print("\n%d thread(s), best of %d (range)\n" % (t, a.repeat))
        print("| run | cells | steps | wall [s] | CPU [s] | 5 / 10 / 20 mm contours [m] |")
        print("|---|---:|---:|---|---:|---|")
        for r in runs:
            rs = results[(r["label"], t)]
            w = sorted(x["wall_s"] for x in rs)
            best = min(rs, key=lambda x: x["wall_s"])
            print("| %s | %d | %d | %.1f (%.1f-%.1f) | %.1f | %s |" % (
                r["label"], best["cells"], best["steps"], w[0], w[0], w[-1], best["cpu_s"],
                " / ".join("%.4f" % c for c in best["contours"])))
    if a.json:
        tmp = a.json + ".tmp"
        with open(tmp, "w") as f:
            json.dump(record, f, indent=1)
            f.write("\n")
        os.replace(tmp, a.json)


if __name__ == "__main__":
    main()
