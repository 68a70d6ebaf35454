"""The C library behind the package: libgranvisc_c.so (granvisc.h), loaded once through ctypes.

Everything that touches the library is here: finding and loading it, the prototypes, the
parameter sets (scene keys and values), the keys each call takes (granvisc_keys), errors turned
into ValueError and the library's warnings into Python warnings (GranviscWarning). The package
keeps no list of parameters of its own: names, units, defaults and ranges come from the library.
"""

from __future__ import annotations

import ctypes
import json
import os
import warnings
from typing import Any, Dict, Iterator, List, Mapping, Optional

ABI = 4  # GRANVISC_C_ABI of the granvisc.h this package is written against


class GranviscWarning(UserWarning):
    """A warning of granvisc: a tensor that could not be evaluated (its results are NaN), a
    trace removed, an ill-posed friction law, ... in the words of the command line."""


def _find_library() -> str:
    """libgranvisc_c.so: $GRANVISC_LIBRARY, else the one beside this package (the build tree, a
    wheel and `cmake --install` all put it there)."""
    env = os.environ.get("GRANVISC_LIBRARY")
    if env:
        return env
    here = os.path.dirname(os.path.abspath(__file__))
    path = os.path.join(here, "libgranvisc_c.so")
    if os.path.exists(path):
        return path
    raise ImportError("granvisc: libgranvisc_c.so not found beside " + here +
                      "; set GRANVISC_LIBRARY to its path")


library_path = _find_library()
lib = ctypes.CDLL(library_path)
_dbl = ctypes.POINTER(ctypes.c_double)
_sz = ctypes.c_size_t
lib.granvisc_abi.restype = ctypes.c_int
lib.granvisc_abi.argtypes = []
if lib.granvisc_abi() != ABI:
    raise ImportError("granvisc: %s has C interface ABI %d; this package needs %d"
                      % (library_path, lib.granvisc_abi(), ABI))
lib.granvisc_params_new.restype = ctypes.c_void_p
lib.granvisc_params_new.argtypes = []
lib.granvisc_params_free.restype = None
lib.granvisc_params_free.argtypes = [ctypes.c_void_p]
lib.granvisc_params_set.restype = ctypes.c_int
lib.granvisc_params_set.argtypes = [ctypes.c_void_p, ctypes.c_char_p, ctypes.c_double]
lib.granvisc_params_set_text.restype = ctypes.c_int
lib.granvisc_params_set_text.argtypes = [ctypes.c_void_p, ctypes.c_char_p, ctypes.c_char_p]
lib.granvisc_keys.restype = ctypes.c_char_p
lib.granvisc_keys.argtypes = [ctypes.c_char_p]
lib.granvisc_default_surface.restype = ctypes.c_char_p
lib.granvisc_default_surface.argtypes = []
lib.granvisc_evaluate.restype = ctypes.c_int
lib.granvisc_evaluate.argtypes = [ctypes.c_void_p, ctypes.c_char_p, ctypes.c_uint, _sz, _dbl, _dbl, _sz,
                                  _dbl, _dbl, _dbl, _dbl, _dbl]
lib.granvisc_element.restype = ctypes.c_char_p
lib.granvisc_element.argtypes = [ctypes.c_void_p, _sz, _sz, _dbl, _dbl, _sz]
PROGRESS = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_double, ctypes.c_double, ctypes.c_void_p)
lib.granvisc_run.restype = ctypes.c_void_p
lib.granvisc_run.argtypes = [ctypes.c_char_p, ctypes.c_char_p, ctypes.c_char_p, PROGRESS, ctypes.c_void_p]
lib.granvisc_resume.restype = ctypes.c_void_p
lib.granvisc_resume.argtypes = [ctypes.c_char_p, ctypes.c_char_p, PROGRESS, ctypes.c_void_p]
lib.granvisc_result_status.restype = ctypes.c_int
lib.granvisc_result_status.argtypes = [ctypes.c_void_p]
for _f in ("granvisc_result_message", "granvisc_result_document", "granvisc_result_warnings"):
    getattr(lib, _f).restype = ctypes.c_char_p
    getattr(lib, _f).argtypes = [ctypes.c_void_p]
lib.granvisc_result_arrays.restype = _sz
lib.granvisc_result_arrays.argtypes = [ctypes.c_void_p]
for _f in ("granvisc_result_array_name", "granvisc_result_array_unit"):
    getattr(lib, _f).restype = ctypes.c_char_p
    getattr(lib, _f).argtypes = [ctypes.c_void_p, _sz]
lib.granvisc_result_array.restype = _dbl
lib.granvisc_result_array.argtypes = [ctypes.c_void_p, _sz, ctypes.POINTER(_sz), ctypes.POINTER(ctypes.POINTER(_sz))]
lib.granvisc_result_free.restype = None
lib.granvisc_result_free.argtypes = [ctypes.c_void_p]
# granvisc_result_status
COMPLETED, FAILED, REFUSED, STOPPED = 0, 1, 2, 3
for _f in ("granvisc_warnings", "granvisc_last_error", "granvisc_surface_names", "granvisc_version"):
    getattr(lib, _f).restype = ctypes.c_char_p
    getattr(lib, _f).argtypes = []
STRICT = 1  # GRANVISC_STRICT


def text(raw: Optional[bytes]) -> str:
    return raw.decode() if raw is not None else ""


def version() -> str:
    return text(lib.granvisc_version())


def surface_names() -> tuple:
    return tuple(text(lib.granvisc_surface_names()).split(", "))


def default_surface() -> str:
    return text(lib.granvisc_default_surface())


_keys: Dict[str, List[Dict[str, Any]]] = {}


def keys(call: str) -> List[Dict[str, Any]]:
    """The keys `call` ("viscosity", "element") takes, from the library (granvisc_keys)."""
    if call not in _keys:
        raw = lib.granvisc_keys(call.encode())
        if raw is None:
            raise ValueError(text(lib.granvisc_last_error()))
        _keys[call] = json.loads(raw)
    return _keys[call]


def error() -> ValueError:
    """The library's last refusal, as the exception to raise."""
    return ValueError(text(lib.granvisc_last_error()))


def emit_warnings(stacklevel: int) -> None:
    """The last call's warnings (granvisc_warnings), each as a GranviscWarning."""
    emit_text_warnings(text(lib.granvisc_warnings()), stacklevel + 1)


def emit_text_warnings(lines: str, stacklevel: int) -> None:
    """Warnings, one per line, each as a GranviscWarning."""
    for line in lines.splitlines():
        warnings.warn(line, GranviscWarning, stacklevel=stacklevel + 1)


class Params:
    """A granvisc_params holding the given parameters (Python name -> value; None: left out) of
    `call`; a context manager that frees it. Names are the keys' last parts ("phi_deg" for
    material.phi_deg, "friction" for effects.friction)."""

    def __init__(self, call: str, function: str, given: Mapping[str, Any],
                 aliases: Optional[Mapping[str, str]] = None):
        by_name = {k["name"]: k for k in keys(call)}
        self.aliases = aliases or {}
        self.handle = lib.granvisc_params_new()
        if not self.handle:
            raise MemoryError(text(lib.granvisc_last_error()))
        try:
            for name, value in given.items():
                if value is None:
                    continue
                key = by_name.get(name)
                if key is None:
                    raise TypeError("%s() got an unexpected keyword argument %r (known: %s)"
                                    % (function, name, ", ".join(by_name)))
                self._set(key, value)
        except BaseException:
            self.close()
            raise

    def _set(self, key: Dict[str, Any], value: Any) -> None:
        path = key["key"].encode()
        if key["type"] in ("string", "string_list"):
            if isinstance(value, str):
                t = value
            elif key["type"] == "string_list" and isinstance(value, (list, tuple)) and \
                    all(isinstance(v, str) for v in value):
                t = ",".join(value)
            else:
                raise TypeError("%s: %r is not %s" % (self.aliases.get(key["name"], key["name"]), value,
                                                      "a name" if key["type"] == "string"
                                                      else "a name or a list of names"))
            rc = lib.granvisc_params_set_text(self.handle, path, t.encode())
        else:
            if isinstance(value, (bool, str)) or not hasattr(value, "__float__"):
                raise TypeError("%s: %r is not a number" % (self.aliases.get(key["name"], key["name"]), value))
            rc = lib.granvisc_params_set(self.handle, path, float(value))
        if rc != 0:
            raise error()

    def close(self) -> None:
        if self.handle:
            lib.granvisc_params_free(self.handle)
            self.handle = None

    def __enter__(self) -> "Params":
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()


def parameter_lines(call: str) -> Iterator[str]:
    """One docstring line per key of `call`: name [unit], default, meaning."""
    for k in keys(call):
        unit = " [%s]" % k["unit"] if k["unit"] else ""
        default = k["default"]
        shown = "None" if default is None else (",".join(default) if isinstance(default, list) else repr(default))
        yield "    %s%s = %s: %s" % (k["name"], unit, shown, k["help"])
