"""The solvers from Python: granvisc.collapse and granvisc.shallow, through granvisc_run, the C
interface's one entry point for both (and granvisc_resume for a stopped collapse) (a scene in; the document of `granvisc collapse --run
--json` or `granvisc shallow --json` and named arrays out). The scene keys are the command
line's; the package keeps no list of them: the C library checks every key and value."""

from __future__ import annotations

import ctypes
import json
import os
import signal
import sys
import threading
from typing import Any, Callable, Dict, List, Mapping, Optional, Tuple, Union

import numpy as np

from . import _capi
from ._fields import Fields, stack_models

Scene = Union[None, str, "os.PathLike[str]", Mapping[str, Any]]
#: progress(fraction [0, 1] of the study, simulated time [s]); returning True asks to stop.
ProgressCallback = Callable[[float, float], Optional[bool]]


class RunError(RuntimeError):
    """A computation that failed (the command line's exit code 1: a blow-up, a step or wall-time
    budget spent, a failed IDA solve), in the command line's words; `result` holds what was
    computed (the document and the fields up to the failure), or None."""

    def __init__(self, message: str, result: Optional[Fields]):
        super().__init__(message)
        self.result = result


def _plain(value: Any) -> Any:
    """numpy numbers and arrays as JSON values."""
    if hasattr(value, "tolist"):
        return value.tolist()
    raise TypeError("%r is not a scene value (a number, a string, a list or a dict)" % (value,))


def _scene_args(function: str, scene: Scene, keys: Mapping[str, Any]) -> Tuple[Optional[str], Optional[str]]:
    """(scene file, scene JSON) for granvisc_run: `scene` a dict or a path; the keyword
    overrides, each a section of the scene as a dict (numerics={"cell": 0.01}) or one key by its
    dotted path (**{"numerics.cell": 0.01}), over it."""
    over: Dict[str, Any] = {}
    for name, value in keys.items():
        if "." in name:
            section, key = name.split(".", 1)
            over.setdefault(section, {})[key] = value
        elif isinstance(value, Mapping):
            over.setdefault(name, {}).update(value)
        else:
            raise TypeError("%s(): %s=%r: expected a section of the scene as a dict (numerics={\"cell\": 0.01}) "
                            "or a key by its path (**{\"numerics.cell\": 0.01})" % (function, name, value))
    path: Optional[str] = None
    if scene is None:
        doc: Dict[str, Any] = {}
    elif isinstance(scene, Mapping):
        doc = {k: dict(v) if isinstance(v, Mapping) else v for k, v in scene.items()}
    elif isinstance(scene, (str, os.PathLike)):
        path, doc = os.fspath(scene), {}
    else:
        raise TypeError("%s(): scene=%r: expected a dict or the path of a scene file" % (function, scene))
    for section, values in over.items():
        if isinstance(doc.get(section), dict):
            doc[section].update(values)
        else:
            doc[section] = values
    text = json.dumps(doc, default=_plain) if doc or path is None else None
    return path, text


def _stderr_progress(command: str) -> ProgressCallback:
    shown = [-1]

    def report(fraction: float, time: float) -> None:
        percent = int(100 * fraction)
        if percent != shown[0]:
            shown[0] = percent
            at = "  t = %.4f s" % time if time > 0 else ""
            sys.stderr.write("\rgranvisc %s: %3d%%%s   " % (command, percent, at))
            sys.stderr.flush()

    return report


def _arrays(res: int) -> Dict[str, Tuple[np.ndarray, str]]:
    out: Dict[str, Tuple[np.ndarray, str]] = {}
    for i in range(_capi.lib.granvisc_result_arrays(res)):
        ndim = _capi._sz()
        shape = ctypes.POINTER(_capi._sz)()
        data = _capi.lib.granvisc_result_array(res, i, ctypes.byref(ndim), ctypes.byref(shape))
        dims = tuple(shape[k] for k in range(ndim.value))
        n = int(np.prod(dims, dtype=np.int64))
        values = np.ctypeslib.as_array(data, shape=(n,)).copy() if n else np.empty(0)
        name = _capi.text(_capi.lib.granvisc_result_array_name(res, i))
        out[name] = (values.reshape(dims), _capi.text(_capi.lib.granvisc_result_array_unit(res, i)))
    return out


def run(command: str, function: str, scene: Scene, keys: Mapping[str, Any],
        progress: Union[None, bool, ProgressCallback],
        resume: Optional[str] = None) -> Tuple[int, str, Dict[str, Any], Dict[str, Any]]:
    """granvisc_run (granvisc_resume for a folder to `resume`): (status, message, document,
    arrays); Ctrl-C stops the run cleanly and raises KeyboardInterrupt, a bad key or value raises
    ValueError in the command line's words."""
    path, text = _scene_args(function, scene, keys)
    if progress is None:
        progress = sys.stderr.isatty()
    report: Optional[ProgressCallback] = _stderr_progress(command) if progress is True else (
        progress if callable(progress) else None)
    state: Dict[str, Any] = {"interrupted": False, "asked": False, "error": None}

    def callback(fraction: float, time: float, user: Any) -> int:
        # ctypes swallows an exception raised here: it is kept, and the run asked to stop
        try:
            if report is not None and report(fraction, time) is True and callable(progress):
                state["asked"] = True
        except KeyboardInterrupt:
            state["interrupted"] = True
        except BaseException as e:  # the user's callback failed: stop, raise it afterwards
            state["error"] = e
        return 1 if state["interrupted"] or state["asked"] or state["error"] else 0

    def on_sigint(signum: int, frame: Any) -> None:
        state["interrupted"] = True

    c_callback = _capi.PROGRESS(callback)
    own_handler = threading.current_thread() is threading.main_thread() and \
        signal.getsignal(signal.SIGINT) is signal.default_int_handler
    if own_handler:
        previous = signal.signal(signal.SIGINT, on_sigint)
    try:
        if resume is not None:
            res = _capi.lib.granvisc_resume(os.fsencode(resume), text.encode() if text is not None else None,
                                            c_callback, None)
        else:
            res = _capi.lib.granvisc_run(command.encode(), os.fsencode(path) if path is not None else None,
                                         text.encode() if text is not None else None, c_callback, None)
    finally:
        if own_handler:
            signal.signal(signal.SIGINT, previous)
    if progress is True:
        sys.stderr.write("\n")
    if not res:
        raise MemoryError("granvisc_run: out of memory")
    try:
        status = _capi.lib.granvisc_result_status(res)
        message = _capi.text(_capi.lib.granvisc_result_message(res))
        raw = _capi.text(_capi.lib.granvisc_result_document(res))
        warnings_text = _capi.text(_capi.lib.granvisc_result_warnings(res))
        arrays = _arrays(res)
    finally:
        _capi.lib.granvisc_result_free(res)
    _capi.emit_text_warnings(warnings_text, stacklevel=3)
    if state["interrupted"]:
        raise KeyboardInterrupt("granvisc %s: %s" % (command, message or "stopped"))
    if state["error"] is not None:
        raise state["error"]
    if status == _capi.REFUSED:
        raise ValueError(message)
    return status, message, json.loads(raw) if raw else {}, arrays


def _finish(status: int, message: str, result: Fields) -> Fields:
    if status == _capi.FAILED:
        raise RunError(message, result)
    return result


def collapse(scene: Scene = None, *, progress: Union[None, bool, ProgressCallback] = None,
             resume: Union[None, str, "os.PathLike[str]"] = None, **keys: Any) -> Fields:
    """Run `granvisc collapse --run --json` in process: the axisymmetric collapse (paper
    section 4) of the scene, with granvisc's own solver, for each model of
    effects.yield_surface.

    scene: a dict in the scene format (sections material, geometry, numerics, effects, output:
    `granvisc collapse --print-scene` shows every key with its default), or the path of a scene
    file (read as --scene reads it). keys: overrides over the scene, each a section as a dict,
    e.g. ``numerics={"cell": 0.01}, effects={"yield_surface": ["dp", "mn"]}``, or one key by its
    dotted path, ``**{"numerics.cell": 0.01}``. Keys and values are checked by the C library as
    the command line checks them: a bad one raises ValueError with the command line's message
    ("numerics.cell: 0 m is out of range: expected ...", "numerics.cel: unknown key for
    collapse"). output.folder set writes the folder `--out` writes (granvisc.load reads it).
    progress: None (a line on stderr when it is a terminal), True (always), False (none), or a
    callable progress(fraction, time [s]) called before every time step; returning True stops
    the run cleanly after the step (the document then holds the state reached, status
    "interrupted"). Ctrl-C stops the run after its current step and raises KeyboardInterrupt.
    A run that fails (a blow-up, max_steps or max_wall_s reached) raises RunError with the
    command line's message; its `result` holds what was computed.
    resume: the output folder of a run stopped (by progress, Ctrl-C, max_steps, max_wall_s) or
    killed, to go on with instead of a new run (`granvisc collapse --resume DIR`): its scene
    comes from its restart state, so `scene` is not given and keys may set only
    numerics.max_steps, max_wall_s, checkpoint_every_s and threads; the study then ends in the
    folder as it would have never interrupted, and the fields returned are those of the runs of
    this call (the resumed model's from where it went on).

    Returns a dict: "document" the --json document (a dict: case, runs, units, version, resolved
    scene), "model" the models run (names), coordinates "time" (n_t,) [s] (the write times, and
    the time a run stopped at), "r" (n_r,) and "z" (n_z,) [m] (cell centres), "h" (n_model,
    n_t, n_r) [m] the deposit profile h(r), and on the grid (n_model, n_t, n_z, n_r): "alpha"
    [-], "u" and "w" [m/s] (radial and vertical velocity), "p" [Pa], "normD" [1/s]
    (||D|| = sqrt(tr(D^2)/2), paper eq. 8), "theta_deg" [deg] (Lode angle, 0 at rest, NaN where there is
    no sand), "eta" [Pa s]; NaN where a model has no state at a time; "units" the unit of each array.
    granvisc.to_dataset turns it into an xarray Dataset."""
    if resume is not None and scene is not None:
        raise TypeError("collapse(): scene and resume=%r: choose one (a resumed run's scene comes from its "
                        "restart state)" % (os.fspath(resume),))
    status, message, doc, arrays = run("collapse", "collapse", scene, keys, progress,
                                       os.fspath(resume) if resume is not None else None)
    return _finish(status, message, stack_models(doc, arrays) if doc else {"document": doc})


def shallow(scene: Scene = None, *, progress: Union[None, bool, ProgressCallback] = None,
            **keys: Any) -> Fields:
    """Run `granvisc shallow --json` in process: the inclined layer on SUNDIALS IDA (paper
    section 5), mode 1d (the steady layer against Bagnold) or quasi2d (the epsilon sweep).

    scene and keys: as for collapse (`granvisc shallow --print-scene` lists the keys), e.g.
    ``geometry={"mode": "1d"}, numerics={"nz": 128}``; a bad key or value raises ValueError
    in the command line's words. progress: as for collapse (called before every IDA step of a 1D
    run; in quasi-2D after every step any of the sweep's worker threads takes, from this thread);
    returning True stops within a step (each worker ends the step it is in), and a stopped study
    returns an empty "document" and no arrays in quasi-2D (1D: the runs completed); Ctrl-C stops
    the same way and raises KeyboardInterrupt. output={"folder": DIR} writes the folder --out
    writes.
    A failed IDA solve raises RunError.

    Returns a dict: "document" the --json document ("shallow-1d" or "shallow-quasi2d"), "units"
    the unit of each array, and
      1d: "model" (names), "z" (n_z,) [m] (cell centres), "u" and "u_exact" (n_model, n_z)
        [m/s] (the steady velocity and Bagnold's, NaN when there is none);
      quasi2d: per run of the document's "runs" (eps-major): "eps" (n_run,), "model" (names),
        "x" and "depth" (n_run, n_station) [m], "sigma" (n_face,) the faces' z / h (0: the bed,
        1: the surface), and the depth profile at every station (n_run, n_station, n_face):
        "z" [m] (sigma times the depth), "u" [m/s] (the velocity at the faces, from the
        solver's cell centres: solver1d/README.md), "theta_deg" [deg] (Lode angle), "normD"
        [1/s] (||D|| = sqrt(tr(D^2)/2), eq. 8), "tau_xx", "tau_yy", "tau_zz", "tau_xz" [Pa]
        (the deviatoric stress 2 rho nu D; the stress is -p I + tau), "p" [Pa]."""
    status, message, doc, arrays = run("shallow", "shallow", scene, keys, progress)
    out: Fields = {"document": doc, "units": {}}
    models: List[str] = [name[:-2] for name in arrays if name.endswith("/z")]
    if models:
        out["model"] = models
        out["z"] = arrays[models[0] + "/z"][0]
        out["units"]["z"] = "m"
        for name in ("u", "u_exact"):
            out[name] = np.stack([arrays[m + "/" + name][0] for m in models])
            out["units"][name] = arrays[models[0] + "/" + name][1]
    elif "eps" in arrays:
        out["model"] = [r["model"] for r in doc.get("runs", [])]
        for name, (values, unit) in arrays.items():
            out[name] = values
            out["units"][name] = unit
    return _finish(status, message, out)
