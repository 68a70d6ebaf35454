"""What the example scripts share (standard library only): finding and running granvisc, OpenFOAM's
environment and plug-in, reading the fields OpenFOAM writes, and the deposit's measures computed
as granvisc's module computes them (lib/axisym diagnostics.hpp).

Each script imports it from its own folder:

    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    from granvisc_examples import REPO, log, run_granvisc  # noqa: E402

Messages (log, and the errors of the helpers) start with the running script's name.
"""
import json
import os
import platform
import re
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
PROG = os.path.splitext(os.path.basename(sys.argv[0]))[0]


def log(msg):
    """Progress on stderr, prefixed with the script's name."""
    print(PROG + ": " + msg, file=sys.stderr, flush=True)


def fail(msg):
    """Stop with a one-line error naming the script (exit 1)."""
    sys.exit(PROG + ": " + msg)


# ---------------------------------------------------------------- granvisc
def find_granvisc(path):
    """The granvisc executable: `path` if it exists, else granvisc on PATH; stop when neither."""
    exe = path if os.path.exists(path) else shutil.which("granvisc")
    if not exe:
        fail("granvisc not found at %s or on PATH (build it, or pass --granvisc)" % path)
    return exe


def run_granvisc(exe, args, failures=None):
    """Run granvisc with args (which end in --json) and return its JSON document; stop on failure,
    or, given a list `failures`, append the failure's message to it and return None."""
    out = subprocess.run([exe] + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if out.returncode != 0:
        msg = "granvisc %s failed (exit %d): %s" % (" ".join(args), out.returncode, out.stderr.strip())
        if failures is None:
            fail(msg)
        failures.append(msg)
        log(msg)
        return None
    return json.loads(out.stdout)


def machine():
    """The processor, the number of cores and the system, for the record of a measurement."""
    model = ""
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return {"cpu": model, "cores": os.cpu_count(), "system": platform.platform()}


# ---------------------------------------------------------------- OpenFOAM
def openfoam_env():
    """The environment for a written case's Allrun (WM_PROJECT_DIR defaults to /usr/share/openfoam)."""
    env = dict(os.environ)
    env.setdefault("WM_PROJECT_DIR", "/usr/share/openfoam")
    return env


def install_plugin(case_dir, env, built=None):
    """The case's plug-in library: a copy of `built` (every case written by granvisc has the same
    sources) or, without one, built by './Allrun plugin' (wmake). Returns the library's path, to
    pass as `built` for the next case (copy it elsewhere first if the case is removed)."""
    lib = os.path.join(case_dir, "plugin", "lib", "libgranularViscosity.so")
    if built:
        os.makedirs(os.path.dirname(lib), exist_ok=True)
        shutil.copy(built, lib)
    elif subprocess.run(["./Allrun", "plugin"], cwd=case_dir, env=env).returncode != 0:
        fail("building the plug-in failed, see %s/log.wmake" % case_dir)
    return lib


def time_dirs(case_dir):
    """{time: folder name} of the case's numeric time folders (OpenFOAM writes 5e-05 too)."""
    out = {}
    for d in os.listdir(case_dir):
        try:
            out[float(d)] = d
        except ValueError:
            pass
    return out


def _internal_field(path, tokens):
    """The nonuniform internalField of an ascii field as floats, tokens(text after the list's
    opening parenthesis) giving one string per value; None if the field is uniform."""
    with open(path) as f:
        text = f.read()
    rest = text[text.index("internalField") + len("internalField"):].lstrip()
    if rest.startswith("uniform"):
        return None
    rest = rest[rest.index(">") + 1:]
    m = re.match(r"\s*(\d+)\s*\(", rest)
    n = int(m.group(1))
    return [float(v) for v in tokens(rest[m.end():])[:n]]


def read_internal_field(path):
    """internalField of an ascii OpenFOAM scalar field as a list of floats (None if uniform)."""
    return _internal_field(path, lambda body: body.split(")", 1)[0].split())


def read_vector_x(path):
    """x components of the internalField of an ascii OpenFOAM vector field (None if uniform)."""
    return _internal_field(path, lambda body: re.findall(r"\(\s*([^\s()]+)\s+[^\s()]+\s+[^\s()]+\s*\)", body))


# ---------------------------------------------------------------- the deposit
def profile(alpha, nr, nz, cell):
    """h(r_i) = sum_j alpha_ij dz; blockMesh numbers the cells of the one block r fastest."""
    return [sum(alpha[i + nr * j] for j in range(nz)) * cell for i in range(nr)]


def runout_radius(h, cell, threshold):
    """As granvisc::axisym::runout_radius: first drop below threshold, linear between centres."""
    nr = len(h)
    i0 = 0
    while i0 < nr and h[i0] < threshold:
        i0 += 1
    if i0 == nr:
        return 0.0
    for i in range(i0 + 1, nr):
        if h[i] < threshold:
            r1, r2 = (i - 0.5) * cell, (i + 0.5) * cell
            return r1 + (h[i - 1] - threshold) / (h[i - 1] - h[i]) * (r2 - r1)
    return nr * cell


def sand_beyond(h, cell, r_front):
    """As granvisc::axisym::sand_beyond: share of the volume in the columns beyond r_front."""
    total = sum(hi * (i + 0.5) for i, hi in enumerate(h))
    beyond = sum(hi * (i + 0.5) for i, hi in enumerate(h) if (i + 0.5) * cell > r_front)
    return beyond / total if total > 0 else 0.0
