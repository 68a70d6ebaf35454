"""The viscosity of many strain-rate tensors: granvisc.viscosity, kinematic_viscosity and
evaluate, through granvisc_evaluate (the numbers and the refusals of `granvisc element --batch`)."""

from __future__ import annotations

import ctypes
from typing import Any, Dict, Optional, Tuple

import numpy as np
import numpy.typing as npt

from . import _capi

_dbl = ctypes.POINTER(ctypes.c_double)
_OUTPUTS = ("eta", "nu", "tdev_norm_over_p", "tdev_relative_to_dp", "theta")


def tensors(D: npt.ArrayLike, components: int = 6) -> np.ndarray:
    """D as a C-contiguous float64 array of shape (..., 6) (xx yy zz xy xz yz); a (..., 3, 3)
    array gives its symmetric part, or with components=9 its nine components row-major."""
    D = np.asarray(D, dtype=np.float64)
    if D.ndim >= 2 and D.shape[-2:] == (3, 3):
        if components == 9:
            return np.ascontiguousarray(D.reshape(D.shape[:-2] + (9,)))
        D = np.stack([D[..., 0, 0], D[..., 1, 1], D[..., 2, 2], 0.5 * (D[..., 0, 1] + D[..., 1, 0]),
                      0.5 * (D[..., 0, 2] + D[..., 2, 0]), 0.5 * (D[..., 1, 2] + D[..., 2, 1])], axis=-1)
    if D.ndim < 1 or D.shape[-1] != 6:
        raise ValueError("D: shape %s: expected (..., 6) (xx yy zz xy xz yz) or (..., 3, 3)" % (D.shape,))
    return np.ascontiguousarray(D)


def pressures(p: npt.ArrayLike, shape: Tuple[int, ...]) -> Tuple[np.ndarray, int]:
    """p as a float64 array and its stride: a number (stride 0: one pressure for all, checked as
    the command line's --p) or an array of D's leading shape `shape` (or one that broadcasts to it)."""
    try:
        p = np.asarray(p, dtype=np.float64)
    except (TypeError, ValueError):
        raise TypeError("p: %r is not a number or an array of numbers" % (p,)) from None
    if p.ndim == 0:
        return np.ascontiguousarray(p.reshape(1)), 0
    try:
        p = np.broadcast_to(p, shape)
    except ValueError:
        raise ValueError("p: shape %s: expected a number or an array of D's leading shape %s"
                         % (p.shape, shape)) from None
    return np.ascontiguousarray(p.reshape(-1)), 1


def _ptr(a: Optional[np.ndarray]) -> Any:
    return a.ctypes.data_as(_dbl) if a is not None else None


def _evaluate(function: str, D: npt.ArrayLike, p: npt.ArrayLike, model: Optional[str], strict: bool,
              params: Dict[str, Any], wanted: Tuple[str, ...]) -> Dict[str, np.ndarray]:
    if model is not None and not isinstance(model, str):
        raise TypeError("model: %r is not a string" % (model,))
    D = tensors(D)
    shape = D.shape[:-1]
    n = int(np.prod(shape, dtype=np.int64))
    p_arr, stride = pressures(p, shape)
    outs = {k: np.empty(n) for k in wanted}
    with _capi.Params("viscosity", function, params) as prm:
        rc = _capi.lib.granvisc_evaluate(prm.handle, model.encode() if model is not None else None,
                                         _capi.STRICT if strict else 0, n, _ptr(D), _ptr(p_arr), stride,
                                         *(_ptr(outs.get(k)) for k in _OUTPUTS))
    if rc != 0:
        raise _capi.error()
    _capi.emit_warnings(stacklevel=3)
    return {k: v.reshape(shape) for k, v in outs.items()}


def viscosity(D: npt.ArrayLike, p: npt.ArrayLike, model: Optional[str] = None, phi_deg: Optional[float] = None, *,
              strict: bool = False, **params: Any) -> np.ndarray:
    """The viscosity eta [Pa s] on the yield surface `model`, uncapped (+inf at rest), of the
    strain rates D [1/s] at the pressures p [Pa]: the element test's eta, `element --batch`'s
    eta_<model>.

    D: shape (..., 6) (xx yy zz xy xz yz) or (..., 3, 3) (its symmetric part); a trace is removed
    (incompressible flow), with a warning. p: a number (checked as --p: a bad one raises) or an
    array of D's leading shape. model: a name of surface_names() (None: the kernel's default,
    defaults()["model"]). A tensor that cannot be evaluated (a non-finite component, its own p
    not finite and >= 0, von Mises at p = 0 without tau_y) gives NaN and a GranviscWarning, one
    per kind of problem, as `--batch` does; strict=True raises ValueError instead (--strict).
    A bad parameter raises ValueError in the command line's words. The result has D's leading
    shape.

    Parameters (keyword; left out or None: the default, read from the C library):
"""
    return _evaluate("viscosity", D, p, model, strict, dict(params, phi_deg=phi_deg), ("eta",))["eta"]


def kinematic_viscosity(D: npt.ArrayLike, p: npt.ArrayLike, model: Optional[str] = None,
                        phi_deg: Optional[float] = None, *, strict: bool = False, **params: Any) -> np.ndarray:
    """nu = clamp(eta / rho, nu_min, nu_max) [m^2/s], the value the solvers use (eta at rest,
    +inf, gives nu_max), of the strain rates D [1/s] at the pressures p [Pa]. Arguments, bad
    values and parameters as for viscosity().
"""
    return _evaluate("kinematic_viscosity", D, p, model, strict, dict(params, phi_deg=phi_deg), ("nu",))["nu"]


def evaluate(D: npt.ArrayLike, p: npt.ArrayLike, model: Optional[str] = None, phi_deg: Optional[float] = None, *,
             strict: bool = False, **params: Any) -> Dict[str, np.ndarray]:
    """Everything `granvisc element --batch` writes for one surface, as a dict of arrays of D's
    leading shape: eta [Pa s], nu [m^2/s], tdev_norm_over_p [-] (||T_dev|| / p, the norm
    ||A|| = sqrt(tr(A^2)/2) of eq. 8), tdev_relative_to_dp [-] (||T_dev|| relative to
    Drucker-Prager), theta_deg [deg] (the Lode angle of D, eq. 12). Arguments, bad values and
    parameters as for viscosity().
"""
    r = _evaluate("evaluate", D, p, model, strict, dict(params, phi_deg=phi_deg), _OUTPUTS)
    r["theta_deg"] = np.degrees(r.pop("theta"))
    return r


def defaults() -> Dict[str, Any]:
    """The parameters a call takes when they are left out, from the C library: model (the
    kernel's default surface) and every key of viscosity() (material and effects keys of
    `granvisc element --scene-keys`), in the key's unit; None: not set (tau_y: sin(phi) p per
    tensor; i_1n: the lower root of Barker & Gray's C(I))."""
    out: Dict[str, Any] = {"model": _capi.default_surface()}
    for k in _capi.keys("viscosity"):
        out[k["name"]] = k["default"]
    return out


viscosity.__doc__ = (viscosity.__doc__ or "") + "\n".join(_capi.parameter_lines("viscosity")) + "\n"
