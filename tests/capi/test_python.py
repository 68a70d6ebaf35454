"""granvisc's Python module against the command line: granvisc.viscosity / evaluate give the
numbers of `granvisc element --tensor` and `granvisc element --batch` to 1e-13 relative, for
random tensors of many magnitudes, the exact Table 1 directions, at rest and p = 0; its defaults
(granvisc.defaults(), taken from the C library) are the command line's.

Run by ctest: python3 test_python.py GRANVISC_EXE (with PYTHONPATH at the build tree's package)."""

import json
import math
import os
import subprocess
import sys
import tempfile

import numpy as np

import granvisc

EXE = sys.argv[1]
MODELS = granvisc.surface_names()  # the registry's, from the C library
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)


def close(a, b):
    if math.isnan(a) or math.isnan(b):
        return math.isnan(a) and math.isnan(b)
    if math.isinf(a) or math.isinf(b):
        return a == b
    return abs(a - b) <= 1e-13 * max(abs(a), abs(b))


def sample(n, seed=18):
    g = np.random.default_rng(seed)
    s = 1 / math.sqrt(3)
    fixed = np.array([[-2 * s, s, s, 0, 0, 0], [-1, 0, 1, 0, 0, 0], [2 * s, -s, -s, 0, 0, 0],
                      [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0.5, 0]])
    D = g.normal(size=(n - len(fixed), 6)) * 10.0 ** g.uniform(-3, 3, size=(n - len(fixed), 1))
    D = np.vstack([fixed, D])
    p = 10.0 ** g.uniform(-1, 5, size=n)
    p[4] = 0.0
    return D, p


def cli(*args, stdin=None):
    r = subprocess.run([EXE, *args], input=stdin, capture_output=True)
    return r.returncode, r.stdout, r.stderr.decode()


D, p = sample(40)

# 1. granvisc.evaluate against element --tensor --json, tensor by tensor
for m in MODELS:
    r = granvisc.evaluate(D, p, model=m, phi_deg=36.5)
    for i in range(len(D)):
        tensor = " ".join(repr(float(x)) for x in D[i])
        code, out, err = cli("element", "--tensor", tensor, "--p", repr(float(p[i])), "--models", m, "--json")
        if m == "vm" and p[i] == 0:  # tau_y = sin(phi) p = 0: refused by the CLI
            check(code == 2, "vm at p = 0: CLI exit %d" % code)
            continue
        check(code == 0, "element --tensor %s: exit %d %s" % (tensor, code, err))
        doc = json.loads(out)
        res = doc["results"][0]
        ref = {"eta": math.inf if res["eta"] is None else res["eta"],
               "nu": res["nu"], "tdev_norm_over_p": res["tdev_norm_over_p"],
               "tdev_relative_to_dp": res["tdev_relative_to_dp"], "theta_deg": doc["tensor"]["lode_angle_deg"]}
        for k, v in ref.items():
            v = math.nan if v is None else v
            check(close(float(r[k][i]), v), "%s row %d %s: module %r, CLI %r" % (m, i, k, float(r[k][i]), v))
    eta = granvisc.viscosity(D, p, model=m)
    check(np.array_equal(eta, r["eta"]), "%s: viscosity() differs from evaluate()['eta']" % m)

# 2. against element --batch on an .npy of many tensors (numpy's own writer and reader)
D, p = sample(20000, seed=7)
p[4] = 2.0  # p = 0 makes the row bad for von Mises (no tau_y), and a bad row is NaN for every surface
with tempfile.TemporaryDirectory() as tmp:
    src, dst = os.path.join(tmp, "in.npy"), os.path.join(tmp, "out.npy")
    np.save(src, np.column_stack([D, p]))
    code, out, err = cli("element", "--batch", src, "--out", dst, "--models", ",".join(MODELS), "--json")
    check(code == 0, "element --batch: exit %d %s" % (code, err))
    res = np.load(dst)
    check(res.dtype.names[0] == "theta_deg", "the .npy result has named fields: %r" % (res.dtype.names,))
    for m in MODELS:
        r = granvisc.evaluate(D, p, model=m)
        for k in ("eta", "nu", "tdev_norm_over_p", "tdev_relative_to_dp"):
            a, b = r[k], res[k + "_" + m]
            ok = (np.isnan(a) == np.isnan(b)).all()
            fin = np.isfinite(a) & np.isfinite(b)
            ok = ok and (a[~fin & ~np.isnan(a)] == b[~fin & ~np.isnan(b)]).all()
            ok = ok and (np.abs(a[fin] - b[fin]) <= 1e-13 * np.maximum(np.abs(a[fin]), np.abs(b[fin]))).all()
            check(ok, "%s %s: module and --batch differ" % (m, k))
        check(np.allclose(r["theta_deg"], res["theta_deg"], rtol=1e-13, atol=0), "theta_deg differs")

# 3. the defaults are the library's, which are the command line's; None (left out) takes them
code, out, err = cli("element", "--tensor", "0 0 0 0 0.5 0", "--print-scene")
check(code == 0, "element --print-scene: exit %d %s" % (code, err))
scene = json.loads(out)
d = granvisc.defaults()
for k in ("phi_deg", "rho", "nu_min", "nu_max", "strain_rate_floor", "p_min", "tau_y"):
    check(d[k] == scene["material"][k], "default %s: module %r, CLI %r" % (k, d[k], scene["material"][k]))
check(d["mn_calibration"] == scene["effects"]["mn_calibration"], "default mn_calibration %r" % d["mn_calibration"])
check(d["model"] in MODELS, "default model %r" % d["model"])
D, p = sample(200, seed=3)
left_out, given = granvisc.evaluate(D, p), granvisc.evaluate(D, p, **d)
check(all(np.array_equal(left_out[k], given[k], equal_nan=True) for k in given), "left out differs from defaults()")
changed = granvisc.evaluate(D, p, phi_deg=d["phi_deg"] + 1.0, rho=2.0 * d["rho"])
check(not np.array_equal(changed["eta"], given["eta"], equal_nan=True), "phi_deg given is not used")

# 4. shapes, broadcasting, errors
D3 = np.zeros((2, 3, 3, 3))
D3[..., 0, 0], D3[..., 2, 2] = -1.0, 1.0
D3[..., 0, 2] = 0.4  # non-symmetric: its symmetric part
eta = granvisc.viscosity(D3, 1000.0, model="dp")
check(eta.shape == (2, 3), "shape (..., 3, 3) -> %r" % (eta.shape,))
sym = np.array([-1.0, 0, 1, 0, 0.2, 0])
check(close(float(eta[0, 0]), float(granvisc.viscosity(sym, 1000.0, model="dp"))), "3x3 input uses the symmetric part")
check(granvisc.viscosity(np.ones((4, 6)) * sym, np.array([1.0, 2, 3, 4]), model="mc").shape == (4,), "p per tensor")
for bad, text in (((np.ones(5), 1.0), {}), ((sym, 1.0), {"phi_deg": 95})):
    try:
        granvisc.viscosity(*bad, **text)
        failures.append("no error for %r" % (text,))
    except ValueError as e:
        check("expected" in str(e), "error message %r" % str(e))
# an unknown name: the registry's words (unknown_name_message), the same as the command line's
unknown = "unknown yield surface 'xx' (known: "
try:
    granvisc.viscosity(sym, 1.0, model="xx")
    failures.append("no error for model 'xx'")
except ValueError as e:
    check(str(e) == "granvisc: " + unknown + ", ".join(MODELS) + ")", "error message %r" % str(e))
code, out, err = cli("element", "--tensor", "0 0 0 0 0.5 0", "--models", "xx")
check(code == 2 and unknown in err, "element --models xx: exit %d %r" % (code, err))
check(tuple(MODELS[:4]) == ("vm", "dp", "mc", "mn"), "surface names %r" % (MODELS,))
check(granvisc.version().count(".") == 2, "version %r" % granvisc.version())

if failures:
    print("%d failures:" % len(failures))
    for f in failures[:30]:
        print("  " + f)
    sys.exit(1)
print("granvisc Python module: all checks passed (%s)" % granvisc.library_path)
