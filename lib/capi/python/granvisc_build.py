"""setuptools' side of `pip install .` (pyproject.toml at the top of the repository): the
version is CMakeLists.txt's project(VERSION), and build_py runs CMake to build libgranvisc_c.so,
which goes into the package beside its modules. Not part of the installed package.

Environment: GRANVISC_CMAKE_BUILD_DIR, a CMake build tree of granvisc to build the library in
(default: build/python/cmake under the repository; an existing configured tree, such as the one
the tests run from, is reused as it is); CMAKE_BUILD_PARALLEL_LEVEL, the build's jobs (default 2).
"""

import os
import re
import shutil
import subprocess

from setuptools.command.build import build
from setuptools.command.build_py import build_py
from setuptools.command.egg_info import egg_info
from wheel.bdist_wheel import bdist_wheel

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", ".."))


def _version() -> str:
    with open(os.path.join(ROOT, "CMakeLists.txt"), encoding="utf-8") as f:
        m = re.search(r"project\(granvisc\s+VERSION\s+([0-9][0-9.]*)", f.read())
    if not m:
        raise RuntimeError("granvisc_build: no project(granvisc VERSION x.y.z) in " + ROOT + "/CMakeLists.txt")
    return m.group(1)


VERSION = _version()


# setuptools' own files (its build tree, the egg-info) under build/python, beside CMake's usual
# build tree (git ignores both), not in the source tree.
BUILD_BASE = os.path.join(ROOT, "build", "python")


class Build(build):
    def initialize_options(self):
        super().initialize_options()
        self.build_base = BUILD_BASE


class EggInfo(egg_info):
    def initialize_options(self):
        super().initialize_options()
        os.makedirs(BUILD_BASE, exist_ok=True)
        self.egg_base = BUILD_BASE


class BuildPy(build_py):
    """The package's modules, and libgranvisc_c.so built by CMake beside them."""

    def run(self):
        super().run()
        tree = os.environ.get("GRANVISC_CMAKE_BUILD_DIR") or os.path.join(BUILD_BASE, "cmake")
        if not os.path.exists(os.path.join(tree, "CMakeCache.txt")):
            subprocess.check_call(["cmake", "-S", ROOT, "-B", tree, "-DCMAKE_BUILD_TYPE=Release",
                                   "-DGRANVISC_BUILD_TESTS=OFF", "-DGRANVISC_BUILD_BENCHMARKS=OFF"])
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", "2")
        subprocess.check_call(["cmake", "--build", tree, "--target", "granvisc_c", "-j", jobs])
        built = os.path.join(tree, "lib", "capi", "python", "granvisc", "libgranvisc_c.so")
        target = os.path.join(self.build_lib, "granvisc")
        os.makedirs(target, exist_ok=True)
        shutil.copy2(built, os.path.join(target, "libgranvisc_c.so"))


class BdistWheel(bdist_wheel):
    """A wheel for this platform (it holds a shared library) and any Python 3 (ctypes, no
    extension module): py3-none-<platform>."""

    def finalize_options(self):
        super().finalize_options()
        self.root_is_pure = False

    def get_tag(self):
        _, _, plat = super().get_tag()
        return "py3", "none", plat
