#!/usr/bin/env python3
"""Record what granvisc prints and writes for a fixed set of command lines, so that two builds
can be compared number for number (a refactoring must not change any of it).

    python3 tests/cli/record_outputs.py BUILD_A/app/granvisc /tmp/a
    python3 tests/cli/record_outputs.py BUILD_B/app/granvisc /tmp/b
    diff -r /tmp/a /tmp/b

The command lines: every scene of examples/scenes/ (--json and text; the collapses at 5 mm
cells, one thread), the three case prints, OpenFOAM cases of the three domains, each mode of
shallow and element with and without auto (text, --json, --svg, a failed run), --help and
--scene-keys of each subcommand, and bad inputs (stderr and exit code). For each: stdout,
stderr, the exit code and every file written. What differs between two runs of one build is
taken out: wall times (JSON keys wall_s and stage_wall_s, the wall columns of the text
tables) and the version and commit (the JSON key granvisc). Takes about a minute of CPU.
"""
import json
import os
import re
import shutil
import subprocess
import sys

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
SCENES = os.path.join(ROOT, "examples", "scenes")
VOLATILE = {"wall_s", "stage_wall_s", "granvisc"}


def scrub(doc):
    if isinstance(doc, dict):
        return {k: scrub(v) for k, v in doc.items() if k not in VOLATILE}
    if isinstance(doc, list):
        return [scrub(v) for v in doc]
    return doc


def normalise_text(text):
    """JSON documents without their volatile keys; text tables without their wall-time columns."""
    try:
        return json.dumps(scrub(json.loads(text)), indent=1, sort_keys=True) + "\n"
    except ValueError:
        pass
    out = []
    for line in text.splitlines():
        f = line.split()
        if len(f) >= 10 and f[0] in ("dp", "mc", "mn"):  # collapse: model runout ... wall_s E status
            f[7] = "WALL"
            line = " ".join(f)
        elif re.match(r"^  [0-9.e+-]+ +(dp|mc|mn) ", line):  # shallow: ... steps wall
            line = " ".join(line.split()[:-1]) + " WALL"
        elif re.match(r"^  (dp|mc|mn) +[0-9]", line):  # shallow 1d: ... steps wall
            line = " ".join(line.split()[:-1]) + " WALL"
        line = re.sub(r"total [0-9.e+-]+ s on", "total WALL s on", line)
        out.append(line)
    return "\n".join(out) + ("\n" if text.endswith("\n") else "")


def run(binary, out, name, args, cwd):
    p = subprocess.run([binary] + args, cwd=cwd, capture_output=True, text=True)
    for suffix, text in ((".out", p.stdout), (".err", p.stderr)):
        with open(os.path.join(out, name + suffix), "w") as f:
            f.write(normalise_text(text) if text else "")
    with open(os.path.join(out, name + ".rc"), "w") as f:
        f.write(f"{p.returncode}\n")


def collect_files(work, out):
    """Move every file written into out/files/, JSON files scrubbed."""
    dest = os.path.join(out, "files")
    for base, _, files in os.walk(work):
        for fn in files:
            src = os.path.join(base, fn)
            rel = os.path.relpath(src, work)
            target = os.path.join(dest, rel)
            os.makedirs(os.path.dirname(target), exist_ok=True)
            if fn.endswith(".json"):
                with open(src) as f:
                    text = f.read()
                with open(target, "w") as f:
                    f.write(normalise_text(text))
            else:
                shutil.copyfile(src, target)


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: record_outputs.py GRANVISC OUTDIR")
    binary, out = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    if os.path.exists(out):
        shutil.rmtree(out)
    work = os.path.join(out, "work")
    os.makedirs(work)
    cases = []
    five_mm = ["--cell", "5e-3", "--threads", "1"]
    for fn in sorted(os.listdir(SCENES)):
        if not fn.endswith(".json"):
            continue
        path = os.path.join(SCENES, fn)
        name = fn[:-5]
        with open(path) as f:
            command = json.load(f)["command"]
        extra = five_mm if command == "collapse" else []
        svg = ["--svg", name + "-text.svg"] if command in ("element", "shallow") else []
        folder = ["--out", name + "-text"] if command == "collapse" and name != "tall-auto" else []
        cases.append((name + ".json", [command, "--scene", path, "--json"] + extra))
        cases.append((name + ".text", [command, "--scene", path, "--json=false"] + extra + svg + folder))
        cases.append((name + ".print", [command, "--scene", path, "--print-scene"] + extra))
    for case in ("cylinder-low", "cylinder-tall", "ring"):
        cases.append(("case-" + case + ".json", ["collapse", "--case", case, "--json"]))
        cases.append(("case-" + case + ".text", ["collapse", "--case", case]))
    low = ["collapse", "--case", "cylinder-low", "--cell", "1e-2"]
    cases += [
        ("case-mu-i-reg", low + ["--friction", "mu_i_regularised", "--json"]),
        ("case-mu-i", low + ["--friction", "mu_i", "--mn-calibration", "meridian"]),
        ("case-ring-shape", ["collapse", "--case", "cylinder-low", "--shape", "ring", "--r-inner", "0.1"]),
        ("run-legacy", low + ["--run", "--models", "dp", "--t-end", "0.05", "--vtk-format", "legacy",
                              "--out", "legacy", "--threads", "1"]),
        ("run-none", low + ["--run", "--models", "mc,dp", "--t-end", "0.05", "--diagnostics", "none",
                            "--json", "--threads", "1", "--contour-levels", "0.1,0.3"]),
        ("run-step-limit", low + ["--run", "--models", "dp", "--max-steps", "5", "--out", "limited",
                                  "--threads", "1"]),
        ("run-dry", low + ["--run", "--out", "dry", "--dry-run"]),
        ("foam-wedge", ["collapse", "--case", "ring", "--cell", "5e-3", "--openfoam", "foam-wedge", "--json"]),
        ("foam-wedge-text", ["collapse", "--case", "ring", "--cell", "5e-3", "--model", "mn", "--wedge-deg", "3",
                             "--openfoam", "foam-wedge-text", "--procs", "2"]),
        ("foam-quarter", low + ["--openfoam", "foam-quarter", "--openfoam-domain", "quarter", "--json"]),
        ("foam-slope", low + ["--openfoam", "foam-slope", "--openfoam-domain", "slope", "--column", "box",
                              "--slope-deg", "20", "--friction", "mu_i", "--decomposition", "scotch"]),
        ("foam-exists", low + ["--openfoam", "foam-slope"]),
        ("shallow-1d", ["shallow", "--mode", "1d", "--json"]),
        ("shallow-1d-text", ["shallow", "--mode", "1d", "--models", "auto,mc"]),
        ("shallow-march", ["shallow", "--eps", "0.01,0.1", "--formulation", "march", "--models", "dp,auto"]),
        ("element-tensor", ["element", "--tensor", "-2 1 1 0 0 0", "--models", "dp,mc,mn,barodesy"]),
        ("element-tensor-json", ["element", "--tensor", "0 0 0 0 0.5 0", "--p", "1000", "--json"]),
        ("element-auto", ["element", "--tensor", "-1 0.5 0.5 0 0 0", "--models", "auto"]),
        ("element-table1-mu-i", ["element", "--table1", "--friction", "mu_i", "--json"]),
        ("element-table1-auto", ["element", "--table1", "--models", "auto"]),
        ("element-table1-auto-json", ["element", "--table1", "--models", "dp,auto", "--json"]),
        ("element-lode-json", ["element", "--lode-sweep", "7", "--models", "dp,mc,mn,vm", "--json"]),
        ("element-lode-text", ["element", "--lode-sweep", "7", "--models", "dp,barodesy"]),
        ("element-rest", ["element", "--tensor", "0 0 0 0 0 0", "--models", "dp,mc,mn,vm,barodesy"]),
        ("element-rest-json", ["element", "--tensor", "0 0 0 0 0 0", "--models", "dp,barodesy", "--json"]),
        ("element-regularised-json", ["element", "--tensor", "0 0 0 0 0.5 0", "--friction", "mu_i_regularised",
                                      "--json"]),
        ("element-auto-json-svg", ["element", "--tensor", "-1 0.5 0.5 0 0 0", "--models", "auto", "--json",
                                   "--svg", "element-auto.svg"]),
        ("element-auto-present", ["element", "--tensor", "1 -2 1 0 0 0", "--models", "mn,auto"]),
        ("element-tensor-svg", ["element", "--tensor", "-2 1 1 0 0 0", "--svg", "element-tensor.svg"]),
        ("element-nine", ["element", "--tensor", "0 0 1 0 0 0 0 0 0"]),
        ("element-dry", ["element", "--tensor", "-2 1 1 0 0 0", "--dry-run"]),
        ("shallow-1d-auto-json", ["shallow", "--mode", "1d", "--models", "auto", "--nz", "32", "--json"]),
        ("shallow-1d-fail", ["shallow", "--mode", "1d", "--nz", "16", "--max-steps", "50"]),
        ("shallow-auto-json", ["shallow", "--eps", "0.01,0.5", "--formulation", "march", "--models", "auto",
                               "--json"]),
        ("shallow-auto-text", ["shallow", "--eps", "0.01,0.5", "--formulation", "march", "--models", "auto,mc",
                               "--svg", "shallow-auto.svg"]),
        ("shallow-linear-json", ["shallow", "--eps", "0.01,0.02", "--formulation", "march", "--models", "dp,mc",
                                 "--svg", "shallow-linear.svg", "--mn-calibration", "meridian", "--width-shape",
                                 "linear", "--json"]),
        ("shallow-transient-text", ["shallow", "--eps", "0.02", "--nx", "4", "--models", "dp,mn,auto"]),
        ("shallow-march-fail", ["shallow", "--eps", "0.01", "--formulation", "march", "--max-steps", "5"]),
        ("shallow-dry", ["shallow", "--dry-run", "--json"]),
        ("completion", ["completion"]),
        ("help", ["--help"]),
    ]
    for sub in ("element", "shallow", "collapse"):
        cases.append((sub + "-help", [sub, "--help"]))
        cases.append((sub + "-keys", [sub, "--scene-keys"]))
    bad = {
        "collapse": [["--phi", "95"], ["--phi", "nan"], ["--shape", "cube"], ["--friction", "foo"],
                     ["--mn-calibration", "x"], ["--models", "xx"], ["--models", ""], ["--linear-solver", "x"],
                     ["--advection", "x"], ["--momentum-transport", "x"], ["--wall-viscosity", "x"],
                     ["--threads", "-1"], ["--cell", "0.003"], ["--h0", "0.5"], ["--out", "o"],
                     ["--openfoam", "f", "--run"], ["--openfoam", "f", "--model", "auto"],
                     ["--openfoam", "f", "--openfoam-domain", "quarter", "--wedge-deg", "3"],
                     ["--slope-deg", "10"], ["--openfoam", "f", "--openfoam-domain", "slope", "--column-width", "1"],
                     ["--procs", "0"], ["--openfoam-domain", "quarter", "--run"], ["--solver", "x"],
                     ["--friction", "mu_i_regularised", "--mu-d", "0.9"], ["--openfoam", "f", "--models", "mc"],
                     ["--openfoam", "f", "--out", "x"], ["--run", "--models", "dp", "--auto-tol", "2"],
                     ["--rho", "0.5", "--rho-air", "1"], ["--nu-air", "0"], ["--max-courant", "6"],
                     ["--write-times", "-1"], ["--r-inner", "0.1"], ["--case", "cube"], ["--diagnostics", "x"],
                     ["--rel-tol-pressure", "1"], ["--max-steps", "0"], ["--lode-field-time", "-1"],
                     ["--vtk-format", "x"], ["--gravity", "0"], ["--mu-s", "0.7", "--friction", "mu_i"],
                     ["--i1n", "-1"], ["--openfoam", "f", "--openfoam-time-step", "x"],
                     ["--friction", "mu_i_regularised", "--alpha-reg", "2.5", "--dry-run"]],
        "shallow": [["--mode", "x"], ["--models", "x"], ["--slope-deg", "10"], ["--mode", "1d", "--svg", "a.svg"],
                    ["--mn-calibration", "x"], ["--width-shape", "x"], ["--formulation", "x"], ["--nz", "1"],
                    ["--mu-s", "0.9"], ["--linear-solver", "x"], ["--eps", "0"]],
        "element": [["--tensor", "1 2"], ["--models", "x"], ["--phi", "0"], ["--friction", "x"],
                    ["--table1", "--mn-calibration", "x"]],
    }
    for sub, lines in bad.items():
        for k, args in enumerate(lines):
            cases.append((f"bad-{sub}-{k:02d}", [sub] + args))
    for name, args in cases:
        run(binary, out, name, args, work)
    collect_files(work, out)
    shutil.rmtree(work)
    print(f"{len(cases)} command lines recorded in {out}")


if __name__ == "__main__":
    main()
