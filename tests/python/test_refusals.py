"""Every refusal of the package, in the command line's words: a bad parameter, name or common
pressure raises ValueError (exit 2 there), a tensor that cannot be evaluated gives NaN and one
GranviscWarning per kind of problem (the warnings of `element --batch`), strict=True raises at
the first (--strict); wrong types and shapes raise and name the argument."""

import ctypes
import re
import warnings

import numpy as np
import pytest

import granvisc
from granvisc import _capi

SHEAR = np.array([0, 0, 0, 0, 0.5, 0.0])


@pytest.mark.parametrize("params", [
    {"phi_deg": 95}, {"phi_deg": 0}, {"rho": 0.001}, {"nu_min": -1}, {"nu_max": 1e-6},
    {"strain_rate_floor": -1}, {"p_min": -2}, {"grain_diameter": 0}, {"rho_s": 1e9},
    {"friction": "mu_i", "mu_s": 0.7}, {"friction": "mu_i_regularised", "mu_d": 0.2},
    {"friction": "mu_i_regularised", "i_1n": -1}, {"alpha_reg": 0}, {"tau_y": -5},
    {"friction": "coulomb"}, {"mn_calibration": "xx"},
])
def test_a_bad_parameter_is_refused_in_the_command_lines_words(cli, params):
    with pytest.raises(ValueError) as e:
        granvisc.viscosity(SHEAR, 1000.0, **params)
    assert str(e.value) == cli.error("element", "--tensor", "0 0 0 0 0.5 0", "--p", "1000", params=params)
    with pytest.raises(ValueError) as e2:
        granvisc.element(SHEAR, 1000.0, **params)
    assert str(e2.value) == str(e.value)


def test_a_non_finite_parameter_names_its_key():
    for v in (float("nan"), float("inf")):
        with pytest.raises(ValueError, match=r"^material\.phi_deg: (nan|inf) deg is out of range: expected \(0, 90\)$"):
            granvisc.viscosity(SHEAR, 1.0, phi_deg=v)


def test_the_common_pressure_is_checked_as_p_is(cli):
    for p in ("-1", "1e400"):
        with pytest.raises(ValueError) as e:
            granvisc.viscosity(SHEAR, float(p))
        if p == "-1":
            assert str(e.value) == cli.error("element", "--batch", "-", "--p", p)
    with pytest.raises(ValueError, match=r"^geometry\.p: nan Pa is out of range: expected >= 0$"):
        granvisc.viscosity(SHEAR, float("nan"))


def test_names_are_the_registrys():
    known = ", ".join(granvisc.surface_names())
    with pytest.raises(ValueError, match="^unknown yield surface 'xx' \\(known: %s\\)$" % re.escape(known)):
        granvisc.viscosity(SHEAR, 1.0, model="xx")
    assert granvisc.surface_names()[:4] == ("vm", "dp", "mc", "mn")


def test_wrong_types_and_shapes_name_the_argument():
    with pytest.raises(TypeError, match=r"^viscosity\(\) got an unexpected keyword argument 'phi' \(known: phi_deg, "):
        granvisc.viscosity(SHEAR, 1.0, phi=30)
    with pytest.raises(TypeError, match="^model: 1 is not a string$"):
        granvisc.viscosity(SHEAR, 1.0, model=1)
    with pytest.raises(TypeError, match="^friction: 1 is not a name$"):
        granvisc.viscosity(SHEAR, 1.0, friction=1)
    with pytest.raises(TypeError, match="^phi_deg: 'x' is not a number$"):
        granvisc.viscosity(SHEAR, 1.0, phi_deg="x")
    with pytest.raises(ValueError, match=r"^D: shape \(5,\): expected \(\.\.\., 6\)"):
        granvisc.viscosity(np.ones(5), 1.0)
    with pytest.raises(ValueError, match=r"^p: shape \(3,\): expected a number or an array of D's leading shape \(4,\)$"):
        granvisc.viscosity(np.ones((4, 6)), np.ones(3))
    with pytest.raises(TypeError, match="^p: "):
        granvisc.viscosity(SHEAR, "x")


def bad_rows():
    """Rows of every kind of problem, several of some (row: D, p)."""
    D = np.tile([-1.0, 0, 1, 0, 0.3, 0], (12, 1))
    p = np.full(12, 100.0)
    D[2, 1], D[5, 3], D[9, 0] = np.nan, np.inf, -np.inf
    p[3], p[7] = -1.0, np.nan
    p[10] = 0.0  # von Mises without tau_y has no yield stress there
    D[11, 0] = 1.5  # a trace
    return D, p


def as_python(w):
    """A warning of element --batch on in.npy in the package's words: "tensors", indices from 0."""
    w = w.replace(w.split(": ")[0], "tensors", 1).replace("(--strict)", "(strict)")
    return re.sub(r"row (\d+)", lambda m: "index %d" % (int(m.group(1)) - 1), w)


@pytest.mark.parametrize("model", ["dp", "vm", "mn"])
def test_bad_tensors_give_nan_and_the_warnings_of_element_batch(cli, model):
    D, p = bad_rows()
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        r = granvisc.evaluate(D, p, model=model)
    mine = [str(w.message) for w in caught]
    assert all(w.category is granvisc.GranviscWarning for w in caught)
    res, theirs = cli.batch(D, p, model)
    assert mine == [as_python(w) for w in theirs]
    bad = [2, 3, 5, 7, 9] + ([10] if model == "vm" else [])
    assert len([w for w in mine if "results are NaN" in w]) == (3 if model == "vm" else 2)  # one per kind
    for k in r:
        assert np.isnan(r[k][bad]).all(), k
        assert np.isfinite(np.delete(r[k], bad + [10])).all(), k  # at p = 0, ||T_dev|| / p is NaN
    assert np.isnan(r["eta"][10]) == (model == "vm")
    with pytest.raises(ValueError) as e:
        granvisc.viscosity(D, p, model=model, strict=True)
    assert str(e.value) == as_python(cli.error("element", "--batch", str(cli.tmp / "in.npy"), "--out",
                                               str(cli.tmp / "strict.npy"), "--models", model, "--strict"))
    assert str(e.value).replace("(strict)", "") == "tensors: index 2: Dyy = nan: expected a finite strain rate [1/s] "


def test_an_ill_posed_friction_law_warns_as_the_command_line(cli):
    params = {"friction": "mu_i_regularised", "alpha_reg": 2.5}
    with pytest.warns(granvisc.GranviscWarning) as caught:
        granvisc.viscosity(SHEAR, 1000.0, **params)
    code, out, err = cli.run("element", "--tensor", "0 0 0 0 0.5 0", params=params)
    assert code == 0
    assert [str(w.message) for w in caught] == [e[len("granvisc: warning: "):] for e in err]


def test_the_c_interface_refuses_what_it_cannot_take():
    lib, dbl = _capi.lib, ctypes.POINTER(ctypes.c_double)
    d = (ctypes.c_double * 6)(0, 0, 0, 0, 0.5, 0)
    p = (ctypes.c_double * 1)(1.0)
    out = (ctypes.c_double * 1)()
    assert lib.granvisc_evaluate(None, b"xx", 0, 1, d, p, 0, out, None, None, None, None) == 2
    assert _capi.text(lib.granvisc_last_error()).startswith("unknown yield surface 'xx'")
    assert lib.granvisc_evaluate(None, None, 0, 1, None, p, 0, out, None, None, None, None) == 2
    assert _capi.text(lib.granvisc_last_error()) == "d, p: NULL"
    assert lib.granvisc_evaluate(None, None, 0, 1, d, p, 0, out, None, None, None, None) == 0
    assert _capi.text(lib.granvisc_last_error()) == "" and out[0] > 0
    assert lib.granvisc_element(None, 1, 7, d, p, 0) is None
    assert _capi.text(lib.granvisc_last_error()) == "components = 7: expected 6 (Dxx Dyy Dzz Dxy Dxz Dyz) or 9 (row-major)"
    assert lib.granvisc_keys(b"collapse") is None
    assert lib.granvisc_params_set(None, b"material.rho", 1.0) == 2
    prm = lib.granvisc_params_new()
    try:
        for key, message in ((b"geometry.p", "geometry.p: not a parameter: the tensors and p are the call's arguments"),
                             (b"material.phi", "material.phi: unknown key for element")):
            assert lib.granvisc_params_set(prm, key, 2.0) == 0
            assert lib.granvisc_evaluate(prm, None, 0, 1, d, p, 0, out, None, None, None, None) == 2
            assert _capi.text(lib.granvisc_last_error()) == message
            prm2 = lib.granvisc_params_new()
            lib.granvisc_params_free(prm)
            prm = prm2
        assert lib.granvisc_params_set_text(prm, b"material.rho", b"2e3x") == 0
        assert lib.granvisc_evaluate(prm, None, 0, 1, d, p, 0, out, None, None, None, None) == 2
        assert _capi.text(lib.granvisc_last_error()) == "--rho '2e3x' is not a number"
    finally:
        lib.granvisc_params_free(prm)
    assert lib.granvisc_abi() == _capi.ABI
