"""The element test (paper section 3) from Python: granvisc.element, through granvisc_element
(the records of `granvisc element --tensor ... --json`)."""

from __future__ import annotations

import json
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

from . import _capi
from ._kernel import _ptr, pressures, tensors

Record = Dict[str, Any]


def _nested(records: List[Record], shape: Tuple[int, ...]) -> Any:
    if len(shape) <= 1:
        return records
    step = len(records) // shape[0] if shape[0] else 0
    return [_nested(records[i * step:(i + 1) * step], shape[1:]) for i in range(shape[0])]


def element(D: npt.ArrayLike, p: npt.ArrayLike, models: Union[str, Sequence[str], None] = None,
            phi_deg: Optional[float] = None, **params: Any) -> Union[Record, List[Any]]:
    """The element test of the strain rates D [1/s] at the pressures p [Pa]: per tensor the
    record `granvisc element --tensor "..." --p ... --json` prints - tensor (D used, its
    invariants, Lode angle [deg]), phi_deg, p [Pa], at_rest, norm, one result per model (eta
    [Pa s], tdev_norm_over_p and the other stress ratios [-], T [Pa], the yield residual, nu
    [m^2/s], mu), auto's choice when asked for, effects - without the provenance, units and scene
    the command line adds, plus "warnings", that tensor's. Infinite or undefined values (eta at
    rest) are None.

    D: one tensor, shape (6,) (xx yy zz xy xz yz) or (3, 3) (non-symmetric: its symmetric part is
    used and the skew part reported), or an array of them, (..., 6) or (..., 3, 3). p: a number
    or an array of D's leading shape. One tensor gives one record (a dict), an array nested lists
    of records of D's leading shape. models: names of the element test (surface_names(),
    "barodesy", "auto"), a list or "dp,mc"; None: dp, mc, mn. A tensor the command line refuses
    (a non-finite component, p < 0) raises ValueError in its words ("tensor i: ..." for an
    array); the tensors' warnings (a trace removed, ...) are GranviscWarnings, one per kind.

    Parameters (keyword; left out or None: the default, read from the C library):
"""
    D9 = np.asarray(D, dtype=np.float64)
    single = D9.shape in ((6,), (3, 3))
    D9 = tensors(D9, components=9)
    components = D9.shape[-1]
    shape = D9.shape[:-1]
    n = int(np.prod(shape, dtype=np.int64))
    p_arr, stride = pressures(p, shape)
    given = dict(params, phi_deg=phi_deg)
    if models is not None:
        given["yield_surface"] = models
    with _capi.Params("element", "element", given, aliases={"yield_surface": "models"}) as prm:
        raw = _capi.lib.granvisc_element(prm.handle, n, components, _ptr(D9), _ptr(p_arr), stride)
    if raw is None:
        raise _capi.error()
    _capi.emit_warnings(stacklevel=2)
    records = json.loads(raw)
    return records[0] if single else _nested(records, shape)


element.__doc__ = (element.__doc__ or "") + "\n".join(
    line for line in _capi.parameter_lines("element") if not line.startswith("    yield_surface")) + "\n"
