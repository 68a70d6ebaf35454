"""granvisc for Python: the granular viscosities of Rauter, Barker & Fellin (2020) for numpy
arrays of strain-rate tensors, in process, through granvisc's C interface (libgranvisc_c.so,
granvisc.h) and ctypes. Standard library and numpy only.

    import numpy as np, granvisc
    D = np.random.default_rng(1).normal(size=(1_000_000, 6))   # xx yy zz xy xz yz [1/s]
    eta = granvisc.viscosity(D, p=1000.0, model="mn", phi_deg=36.5)      # [Pa s]
    r = granvisc.evaluate(D, 1000.0, model="mc")   # eta, nu, tdev_norm_over_p, ... per tensor

Conventions as in granvisc: SI units, angles in degrees at the interface (_deg), strain rate
positive in extension, p positive in compression, the norm ||A|| = sqrt(tr(A^2)/2) (paper eq. 8).
D has shape (..., 6) (xx yy zz xy xz yz) or (..., 3, 3) (its symmetric part is used); the trace is
removed (incompressible flow). p is a number or an array of D's leading shape. The numbers are
those of `granvisc element --tensor` (to round-off). Every parameter left out (None) takes the C
library's default (granvisc_default_params, the same as granvisc's): see defaults().
"""

import ctypes
import os

import numpy as np

__all__ = ["viscosity", "kinematic_viscosity", "evaluate", "defaults", "surface_names", "version", "library_path"]


class _Params(ctypes.Structure):
    _fields_ = [
        ("abi", ctypes.c_int),
        ("surface", ctypes.c_char_p),
        ("phi_deg", ctypes.c_double),
        ("rho", ctypes.c_double),
        ("nu_min", ctypes.c_double),
        ("nu_max", ctypes.c_double),
        ("tau_y", ctypes.c_double),
        ("strain_rate_floor", ctypes.c_double),
        ("p_min", ctypes.c_double),
        ("mn_calibration", ctypes.c_char_p),
    ]


def _find_library():
    """libgranvisc_c.so: $GRANVISC_LIBRARY, beside this package (build tree), or the lib folder
    this package is installed under (<prefix>/lib/granvisc/python/granvisc -> <prefix>/lib)."""
    env = os.environ.get("GRANVISC_LIBRARY")
    if env:
        return env
    here = os.path.dirname(os.path.abspath(__file__))
    for folder in (here, os.path.normpath(os.path.join(here, "..", "..", ".."))):
        path = os.path.join(folder, "libgranvisc_c.so")
        if os.path.exists(path):
            return path
    raise ImportError("granvisc: libgranvisc_c.so not found beside " + here +
                      " nor in its lib folder; set GRANVISC_LIBRARY to its path")


library_path = _find_library()
_lib = ctypes.CDLL(library_path)
_dbl = ctypes.POINTER(ctypes.c_double)
_lib.granvisc_default_params.argtypes = [ctypes.POINTER(_Params)]
_lib.granvisc_default_params.restype = None
_lib.granvisc_evaluate.argtypes = [ctypes.POINTER(_Params), ctypes.c_size_t, _dbl, _dbl, ctypes.c_size_t,
                                   _dbl, _dbl, _dbl, _dbl, _dbl]
_lib.granvisc_evaluate.restype = ctypes.c_int
_lib.granvisc_last_error.restype = ctypes.c_char_p
_lib.granvisc_version.restype = ctypes.c_char_p
_lib.granvisc_surface_names.restype = ctypes.c_char_p


def surface_names():
    """The names `model` takes, from the C library's registry (granvisc_surface_names), in
    registry order: vm, dp, mc, mn."""
    return tuple(_lib.granvisc_surface_names().decode().split(", "))


def version():
    """The granvisc version of the loaded library."""
    return _lib.granvisc_version().decode()


_PARAMS = ("model", "phi_deg", "rho", "nu_min", "nu_max", "tau_y", "strain_rate_floor", "p_min", "mn_calibration")


def _default_params():
    prm = _Params()
    _lib.granvisc_default_params(ctypes.byref(prm))
    return prm


def defaults():
    """The parameters a call takes when they are left out (None), from the C library
    (granvisc_default_params): model, phi_deg [deg], rho [kg/m^3], nu_min, nu_max [m^2/s], tau_y [Pa]
    (None: sin(phi) p per tensor), strain_rate_floor [1/s], p_min [Pa], mn_calibration."""
    prm = _default_params()
    return {"model": prm.surface.decode(), "phi_deg": prm.phi_deg, "rho": prm.rho, "nu_min": prm.nu_min,
            "nu_max": prm.nu_max, "tau_y": None if prm.tau_y < 0 else prm.tau_y,
            "strain_rate_floor": prm.strain_rate_floor, "p_min": prm.p_min,
            "mn_calibration": prm.mn_calibration.decode()}


def _tensors(D):
    D = np.asarray(D, dtype=np.float64)
    if D.ndim >= 2 and D.shape[-2:] == (3, 3):
        D = np.stack([D[..., 0, 0], D[..., 1, 1], D[..., 2, 2], 0.5 * (D[..., 0, 1] + D[..., 1, 0]),
                      0.5 * (D[..., 0, 2] + D[..., 2, 0]), 0.5 * (D[..., 1, 2] + D[..., 2, 1])], axis=-1)
    if D.ndim < 1 or D.shape[-1] != 6:
        raise ValueError("D: shape %s: expected (..., 6) (xx yy zz xy xz yz) or (..., 3, 3)" % (D.shape,))
    return np.ascontiguousarray(D)


def _call(D, p, given, wanted):
    model = given["model"]
    if model is not None and not isinstance(model, str):
        raise TypeError("model: %r is not a string" % (model,))
    D = _tensors(D)
    shape = D.shape[:-1]
    n = int(np.prod(shape, dtype=np.int64))
    p = np.asarray(p, dtype=np.float64)
    if p.ndim == 0:
        p_arr, stride = np.ascontiguousarray(p.reshape(1)), 0
    else:
        if p.shape != shape:
            p = np.broadcast_to(p, shape)
        p_arr, stride = np.ascontiguousarray(p.reshape(n)), 1
    prm = _default_params()
    for key, value in given.items():
        if value is None:
            continue
        if key == "model":
            prm.surface = value.encode()
        elif key == "mn_calibration":
            prm.mn_calibration = value.encode()
        else:
            setattr(prm, key, float(value))
    outs = {k: np.empty(n) for k in wanted}

    def ptr(a):
        return a.ctypes.data_as(_dbl) if a is not None else None

    rc = _lib.granvisc_evaluate(ctypes.byref(prm), n, ptr(D), ptr(p_arr), stride,
                                ptr(outs.get("eta")), ptr(outs.get("nu")), ptr(outs.get("tdev_norm_over_p")),
                                ptr(outs.get("tdev_relative_to_dp")), ptr(outs.get("theta")))
    if rc != 0:
        raise ValueError("granvisc: " + _lib.granvisc_last_error().decode())
    return {k: v.reshape(shape) for k, v in outs.items()}


def _given(args):
    return {k: args[k] for k in _PARAMS}


def viscosity(D, p, model=None, phi_deg=None, *, rho=None, nu_min=None, nu_max=None, tau_y=None,
              strain_rate_floor=None, p_min=None, mn_calibration=None):
    """The viscosity eta [Pa s] on the yield surface `model` (one of surface_names()), uncapped
    (+inf at rest), for strain rates D [1/s] and pressures p [Pa]: the element test's eta."""
    return _call(D, p, _given(locals()), ("eta",))["eta"]


def kinematic_viscosity(D, p, model=None, phi_deg=None, *, rho=None, nu_min=None, nu_max=None, tau_y=None,
                        strain_rate_floor=None, p_min=None, mn_calibration=None):
    """nu = clamp(eta / rho, nu_min, nu_max) [m^2/s], the value the solvers use."""
    return _call(D, p, _given(locals()), ("nu",))["nu"]


def evaluate(D, p, model=None, phi_deg=None, *, rho=None, nu_min=None, nu_max=None, tau_y=None,
             strain_rate_floor=None, p_min=None, mn_calibration=None):
    """Everything `granvisc element --batch` writes for one surface, as a dict of arrays:
    eta [Pa s], nu [m^2/s], tdev_norm_over_p [-] (||T_dev||/p), tdev_relative_to_dp [-],
    theta_deg [deg] (the Lode angle, eq. 12)."""
    r = _call(D, p, _given(locals()), ("eta", "nu", "tdev_norm_over_p", "tdev_relative_to_dp", "theta"))
    r["theta_deg"] = np.degrees(r.pop("theta"))
    return r
