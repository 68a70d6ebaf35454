"""tests/python: the granvisc package against the command line. Run by ctest (tests/python/
CMakeLists.txt) with PYTHONPATH at the build tree's package and these variables:
GRANVISC_EXE (the granvisc command line), GRANVISC_BUILD_DIR (the CMake build tree),
GRANVISC_SOURCE_DIR (the repository)."""

import json
import os
import subprocess

import numpy as np
import pytest

import granvisc

EXE = os.environ.get("GRANVISC_EXE", "")
ERROR = "granvisc: error: "
WARNING = "granvisc: warning: "


def pytest_configure(config):
    config.addinivalue_line("markers", "install: builds and installs the package (slow; a ctest of its own)")


class Cli:
    """The granvisc command line, with parameters given as a scene file (by the keys' names)."""

    def __init__(self, tmp_path):
        if not EXE:
            pytest.fail("GRANVISC_EXE is not set: run through ctest")
        self.tmp = tmp_path

    def scene(self, call, params):
        """A scene file setting `params` (Python names, as granvisc's keywords) by their keys."""
        by_name = {k["name"]: k["key"] for k in granvisc.scene_keys(call)}
        doc = {}
        for name, value in params.items():
            section, key = by_name[name].split(".")
            doc.setdefault(section, {})[key] = value
        path = self.tmp / ("scene-%d.json" % len(list(self.tmp.glob("scene-*.json"))))
        path.write_text(json.dumps(doc))
        return str(path)

    def run(self, *args, params=None, call="viscosity"):
        """(exit code, stdout, stderr lines) of `granvisc args...`, params through a scene."""
        cmd = [EXE, *args]
        if params:
            cmd += ["--scene", self.scene(call, params)]
        r = subprocess.run(cmd, capture_output=True, text=True, stdin=subprocess.DEVNULL)
        return r.returncode, r.stdout, r.stderr.splitlines()

    def error(self, *args, params=None, call="viscosity"):
        """The one-line refusal of a command that exits 2, without the program's prefix."""
        code, out, err = self.run(*args, params=params, call=call)
        assert code == 2 and out == "" and len(err) == 1 and err[0].startswith(ERROR), (args, code, err)
        return err[0][len(ERROR):]

    def batch(self, D, p, model, params=None, strict=False):
        """element --batch of the rows D (n, 6) with p per row (or None: --p given in params'
        geometry): (results: structured array, warnings without the prefix)."""
        src, dst = self.tmp / "in.npy", self.tmp / "out.npy"
        np.save(src, np.column_stack([D, p]) if p is not None else D)
        dst.unlink(missing_ok=True)
        args = ["element", "--batch", str(src), "--out", str(dst), "--models", model]
        if strict:
            args.append("--strict")
        code, out, err = self.run(*args, params=params)
        assert code == 0, err
        return np.load(dst), [w[len(WARNING):] for w in err if w.startswith(WARNING)]


@pytest.fixture
def cli(tmp_path):
    return Cli(tmp_path)


def close(a, b, rtol=1e-13):
    """Elementwise: equal to rtol relative, or both NaN, or the same infinity."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    fin = np.isfinite(a) & np.isfinite(b)
    if not np.array_equal(np.isnan(a), np.isnan(b)) or not np.array_equal(a[~fin & ~np.isnan(a)],
                                                                          b[~fin & ~np.isnan(b)]):
        return False
    x, y = a[fin], b[fin]
    return bool(np.all(np.abs(x - y) <= rtol * np.maximum(np.abs(x), np.abs(y))))
