"""The package installed as a user installs it on Debian 12 (its python3 is externally managed,
PEP 668): `pip install .` into a virtual environment with the system's packages, offline and
without build isolation (setuptools, from Debian, driving the CMake build of libgranvisc_c.so,
here in the tests' build tree), and `cmake --install` into a virtual environment's prefix and into
a plain one. Each installed package is imported by a python3 that is given no PYTHONPATH, runs
from outside the source tree, and gives the build tree's numbers."""

import json
import os
import subprocess
import sys

import numpy as np
import pytest

import granvisc

pytestmark = pytest.mark.install
SOURCE = os.environ.get("GRANVISC_SOURCE_DIR", "")
BUILD = os.environ.get("GRANVISC_BUILD_DIR", "")
PYTHON = os.environ.get("GRANVISC_PYTHON", sys.executable)

PROBE = """
import json, sys, importlib.metadata, numpy as np, granvisc
D = np.array([[-1.0, 0, 1, 0, 0.3, 0], [0.3, -0.1, -0.2, 0.25, -0.05, 0.12]])
print(json.dumps({"version": granvisc.__version__, "path": granvisc.library_path, "file": granvisc.__file__,
                  "metadata": importlib.metadata.version("granvisc") if "--pip" in sys.argv else None,
                  "eta": granvisc.viscosity(D, 100.0, model="mn").tolist(),
                  "typed": __import__("os").path.exists(__import__("os").path.join(
                      __import__("os").path.dirname(granvisc.__file__), "py.typed"))}))
"""


def clean_env():
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "GRANVISC_LIBRARY", "PYTHONHOME")}
    env["PIP_NO_INDEX"] = "1"  # offline: no registry is asked
    return env


def probe(python, cwd, *flags):
    r = subprocess.run([python, "-c", PROBE, *flags], capture_output=True, text=True, cwd=cwd, env=clean_env())
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)


def expected():
    """The build tree's numbers (D has a trace: warned about, here as there)."""
    D = np.array([[-1.0, 0, 1, 0, 0.3, 0], [0.3, -0.1, -0.2, 0.25, -0.05, 0.12]])
    with pytest.warns(granvisc.GranviscWarning):
        return granvisc.viscosity(D, 100.0, model="mn").tolist()


def untracked():
    """The files in the source tree that git does not track, ignored ones included, outside
    build*/ (None when the source is no git checkout)."""
    r = subprocess.run(["git", "-C", SOURCE, "status", "--porcelain", "--ignored", "--untracked-files=all"],
                       capture_output=True, text=True)
    if r.returncode != 0:
        return None
    # git quotes a path with spaces ("build/... launcher manifest.xml"): strip the quote first
    return sorted(x for x in r.stdout.splitlines()
                  if x.startswith(("??", "!!")) and not x[3:].lstrip('"').startswith("build"))


def venv(path):
    subprocess.run([PYTHON, "-m", "venv", "--system-site-packages", str(path)], check=True, env=clean_env())
    return str(path / "bin" / "python3")


def test_pip_install_into_a_venv_offline(tmp_path):
    python = venv(tmp_path / "venv")
    env = clean_env()
    env["GRANVISC_CMAKE_BUILD_DIR"] = BUILD  # the library is built (and up to date) in the tests' tree
    before = untracked()
    r = subprocess.run([python, "-m", "pip", "install", "--no-build-isolation", "--no-index", "--no-cache-dir",
                        SOURCE], capture_output=True, text=True, env=env, cwd=tmp_path)
    assert r.returncode == 0, r.stdout + r.stderr
    got = probe(python, tmp_path, "--pip")
    assert got["version"] == got["metadata"] == granvisc.__version__
    assert got["path"].startswith(str(tmp_path / "venv")) and got["typed"]
    assert got["eta"] == expected()
    assert untracked() == before  # nothing written into the source tree (setuptools' files: build/python)


def test_cmake_install_where_the_prefixs_python3_finds_it(tmp_path):
    python = venv(tmp_path / "venv")
    r = subprocess.run(["cmake", "--install", BUILD, "--prefix", str(tmp_path / "venv")], capture_output=True,
                       text=True, env=clean_env())
    assert r.returncode == 0, r.stdout + r.stderr
    got = probe(python, tmp_path)
    assert got["file"].startswith(str(tmp_path / "venv" / "lib")) and got["typed"]
    assert got["version"] == granvisc.__version__ and got["eta"] == expected()
    assert os.path.exists(tmp_path / "venv" / "lib" / "libgranvisc_c.so")  # and for C callers
    # a prefix no python3 searches: the install says which PYTHONPATH finds it
    plain = tmp_path / "plain"
    r = subprocess.run(["cmake", "--install", BUILD, "--prefix", str(plain)], capture_output=True, text=True,
                       env=clean_env())
    assert r.returncode == 0, r.stdout + r.stderr
    line = [x for x in r.stdout.splitlines() if "PYTHONPATH=" in x]
    assert len(line) == 1, r.stdout
    where = line[0].split("PYTHONPATH=")[1].split()[0]
    assert where.startswith(str(plain))
    env = clean_env()
    env["PYTHONPATH"] = where
    r = subprocess.run([PYTHON, "-c", "import granvisc; print(granvisc.__file__)"], capture_output=True, text=True,
                       env=env, cwd=tmp_path)
    assert r.returncode == 0 and r.stdout.startswith(where), r.stderr
